# Pinocchio's C++ ABA for packaging/bench-vs-pinocchio.sh: on the ZORO-1 chain (header-only)
# and on URDF robots (Pinocchio's URDF parser). The Pinocchio of the PyPI wheel (pin, cmeel
# prefix of the venv); its package config carries the compile definitions Pinocchio's headers
# need and finds urdfdom and urdfdom_headers (cmeel-urdfdom, cmeel-urdfdom-headers).
cmake_minimum_required(VERSION 3.16)
project(pinocchio_aba_bench CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
find_package(pinocchio REQUIRED)
add_executable(aba_bench aba_bench.cpp)
target_link_libraries(aba_bench PRIVATE pinocchio::pinocchio_headers)
# Pinocchio's own URDF parser (libpinocchio_parsers of the wheel, urdfdom of cmeel-urdfdom).
add_executable(urdf_aba_bench urdf_aba_bench.cpp)
target_link_libraries(urdf_aba_bench PRIVATE pinocchio::pinocchio_parsers)
# Pinocchio's analytical ABA derivatives against the FMU engine's dual numbers.
add_executable(aba_derivatives_bench aba_derivatives_bench.cpp)
target_link_libraries(aba_derivatives_bench PRIVATE pinocchio::pinocchio_parsers)
