# One folder a plugin: plugins/<kind>/<id>/{CMakeLists.txt, <id>.cpp, <id>_test.cpp}.
add_subdirectory(fap_source/fap_text)
