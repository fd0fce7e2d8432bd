# A project that uses an installed vlmfig (docs/cpp-api.md):
#   cmake -S examples/cpp-consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=<vlmfig prefix>
#   cmake --build /tmp/consumer && /tmp/consumer/vlmfig_consumer examples/listed_1990.toml
cmake_minimum_required(VERSION 3.20)
project(vlmfig_consumer LANGUAGES CXX)

find_package(vlmfig 0.1 REQUIRED)

add_executable(vlmfig_consumer main.cpp)
target_link_libraries(vlmfig_consumer PRIVATE vlmfig::vlmfig)
