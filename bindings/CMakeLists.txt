# bindings/: the models from other languages, above every layer.
#   c/       liboffroad_c, the tyre models behind a C interface (offroad_tyre.h)
add_subdirectory(c)
