# bindings/: the models from other languages, above every layer.
#   c/       liboffroad_c, the tyre models behind a C interface (offroad_tyre.h)
#   python/  the Python module offroad (pybind11, NumPy), built into build/python
add_subdirectory(c)
add_subdirectory(python)
