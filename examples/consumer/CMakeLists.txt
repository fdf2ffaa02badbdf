# An out-of-tree program built against the installed trajan package:
#   cmake --install build --prefix PREFIX
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=PREFIX && cmake --build consumer-build
#   consumer-build/trajan_consumer problems/default.yaml
cmake_minimum_required(VERSION 3.25)
project(trajan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(trajan 0.1 REQUIRED)
add_executable(trajan_consumer main.cc)
target_link_libraries(trajan_consumer PRIVATE trajan::trajan)
