# Pinocchio's C++ ABA on the ZORO-1 chain, for packaging/bench-vs-pinocchio.sh.
# Header-only use of the Pinocchio of the PyPI wheel (pin, cmeel prefix of the venv);
# the package config carries the compile definitions Pinocchio's headers need.
cmake_minimum_required(VERSION 3.16)
project(pinocchio_aba_bench CXX)
set(CMAKE_CXX_STANDARD 17)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(urdfdom_headers_DIR "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
find_package(pinocchio REQUIRED)
add_executable(aba_bench aba_bench.cpp)
target_link_libraries(aba_bench PRIVATE pinocchio::pinocchio_headers)
