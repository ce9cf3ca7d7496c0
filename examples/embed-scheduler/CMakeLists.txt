# A program outside tarn's build that embeds its reflection scheduler: it finds the installed
# package (find_package(tarn), e.g. -DCMAKE_PREFIX_PATH=/opt/tarn or nothing after the Debian
# packages) and links tarn::reflect. Nothing here refers to tarn's source tree.
cmake_minimum_required(VERSION 3.25)
project(embed_scheduler LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(tarn 0.2 REQUIRED)

add_executable(embed-scheduler main.cpp)
target_link_libraries(embed-scheduler PRIVATE tarn::reflect)
