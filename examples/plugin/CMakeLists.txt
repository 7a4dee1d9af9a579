# A controller plugin built outside the auvnav tree, against the installed package:
#   cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=/where/auvnav/is/installed
#   cmake --build build-plugin
#   auvnav run examples/missions/fig10_dynamic.yaml --plugin build-plugin/libcarrot_plugin.so --controller carrot
cmake_minimum_required(VERSION 3.22)
project(carrot_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(auvnav REQUIRED COMPONENTS controllers)  # no LibTorch, HDF5 or YAML needed
add_library(carrot_plugin MODULE carrot.cpp)
target_link_libraries(carrot_plugin PRIVATE auvnav::controllers)
