# examples/embed: Canopy linked into a program of your own.
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<where Canopy is installed>
#   cmake --build build-embed && build-embed/embed bush.png
# or, without CMake:
#   c++ -std=c++20 -O2 main.cpp -o embed $(pkg-config --cflags --libs canopy)
cmake_minimum_required(VERSION 3.20)
project(canopy_embed_example LANGUAGES CXX)

find_package(Canopy CONFIG REQUIRED)
add_executable(embed main.cpp)
target_link_libraries(embed PRIVATE Canopy::canopy)
