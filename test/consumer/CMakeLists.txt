# A C++ program outside the project that uses the installed package, as a user's would:
#   cmake -S test/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX && cmake --build B && B/consumer
# (scripts/test-consumer.sh installs to a temporary prefix, builds this and checks its output).
cmake_minimum_required(VERSION 3.18)
project(corticomap_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(corticomap 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE corticomap::field)
# The installed data folder (coils/, robots/), handed to cm::set_data_directory() in main.cpp.
target_compile_definitions(consumer PRIVATE CONSUMER_DATA_DIR="${corticomap_DATA_DIR}")
