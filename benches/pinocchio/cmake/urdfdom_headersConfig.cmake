# The pin wheel's pinocchioConfig.cmake asks for urdfdom_headers, whose wheel ships no CMake
# config. The benchmark uses no URDF parser, so an empty package satisfies the lookup.
set(urdfdom_headers_FOUND TRUE)
