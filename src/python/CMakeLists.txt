# The Python module `hopf` (build/python/hopf*.so): PYTHONPATH=build/python python3 -c "import hopf"
pybind11_add_module(hopf_python hopf_module.cpp)
set_target_properties(hopf_python PROPERTIES OUTPUT_NAME hopf LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(hopf_python PRIVATE hopf_io)
