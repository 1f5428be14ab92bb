# Analytic submodels of the paper: pure functions, GSL only inside .cpp files
# (Eigen, header-only, for the small dense matrices of the fits).
file(GLOB SEDRANS_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sedrans_models STATIC ${SEDRANS_MODEL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/drag.hpp)
set_target_properties(sedrans_models PROPERTIES LINKER_LANGUAGE CXX)
# Headers are included as "models/xxx.hpp".
target_include_directories(sedrans_models PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(sedrans_models PUBLIC GSL::gsl GSL::gslcblas Eigen3::Eigen)
