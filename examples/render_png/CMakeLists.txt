# render_png: a program outside twinlight's tree, built against an installed twinlight.
#   cmake -S examples/render_png -B build/render_png -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(render_png LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(twinlight REQUIRED CONFIG)
add_executable(render_png main.cpp)
target_link_libraries(render_png PRIVATE twinlight::twinlight)
