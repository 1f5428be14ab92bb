# sedrans_dem: particles, contact laws, neighbour grid, integrator, bed preparation.
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_library(sedrans_dem STATIC particles.cpp neighbor_list.cpp contact_pass.cpp system.cpp system_io.cpp bed.cpp)
target_include_directories(sedrans_dem PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(sedrans_dem PUBLIC sedrans_core Threads::Threads OpenMP::OpenMP_CXX)
# -O3 lets the compiler unroll and schedule the passes. `make` builds with
# Clang (Makefile: SEDRANS_CXX): on the Intel Xeon dev machine its AVX-512
# contact pass is 6-8 % faster than GCC 12's (3D peer scene, whole steps,
# ab_pairs.sh median ratio 0.92-0.94; quasi-2D the same time), with the same
# state hashes; the scalar and batched forms (CPUs without AVX) are faster
# with GCC (--batched-pairs: 90 against 133 ns per particle-step).
# -fno-math-errno: sqrt becomes one instruction (no errno branch); the code
# never reads errno. -fno-trapping-math: the code never enables FP traps, and
# without it GCC would not if-convert the Coulomb branch of the 3D pair kernel
# (sqrt and division under `slide`) for AVX2 / SSE2, so on a CPU without
# AVX-512 the "vectorised" kernel ran scalar (seen on the AMD EPYC Zen 3 dev
# machine: -fopt-info-vec "control flow in loop"). IEEE results are the same.
# Peer scene, 9 interleaved rounds: 143.5 -> 103.4 ns per particle-step (median).
# -ffp-contract=off: no fused multiply-add anywhere in the engine, so the
# hand-written AVX passes (contact_pass.cpp, system.cpp), the compiler-vectorised batched pass
# (whose AVX-512 / AVX2 / SSE2 clones would otherwise contract differently)
# and the scalar code give the same roundings on every x86-64 CPU (test
# vector_and_scalar_gather_scatter_agree); the batched pass lost 6 % by it
# (71.8 -> 76.5 ns on the peer scene), the fused passes never used FMA.
target_compile_options(sedrans_dem PRIVATE $<$<CONFIG:Release>:-O3> -fno-math-errno -fno-trapping-math -ffp-contract=off)
