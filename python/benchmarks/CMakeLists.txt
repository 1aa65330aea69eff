# The C++ side of python/benchmarks/overhead.py: the core's call alone on the same array.
add_executable(python_overhead_driver overhead_driver.cpp)
target_link_libraries(python_overhead_driver PRIVATE holes3d holes3d_warnings)
