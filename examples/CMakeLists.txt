# mfp's examples, built against an installed mfp (scripts/examples.sh):
#   cmake --install build --prefix P
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=P && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
project(mfp_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mfp 0.1 REQUIRED)

add_executable(cloud cloud.cpp)
target_link_libraries(cloud PRIVATE mfp::generator)
add_executable(solve solve.cpp)
target_link_libraries(solve PRIVATE mfp::solver mfp::generator)
add_executable(adapt_steps adapt_steps.cpp)
target_link_libraries(adapt_steps PRIVATE mfp::mfp)
