# A project outside ndrl that links an installed ndrl (tests/package/consumer_test.sh).
cmake_minimum_required(VERSION 3.25)
project(ndrl_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ndrl REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE ndrl::ndrl)
