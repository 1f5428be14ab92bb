# sedrans_dem: particles, contact laws, neighbour grid, integrator, bed preparation.
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_library(sedrans_dem STATIC particles.cpp neighbor_list.cpp system.cpp system_io.cpp bed.cpp)
target_include_directories(sedrans_dem PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sedrans_dem PUBLIC sedrans_core Threads::Threads OpenMP::OpenMP_CXX)
# The hot loop is plain scalar C++; -O3 lets GCC unroll and schedule it.
# -fno-math-errno: sqrt becomes one instruction (no errno branch); the code
# never reads errno.
target_compile_options(sedrans_dem PRIVATE $<$<CONFIG:Release>:-O3> -fno-math-errno)
