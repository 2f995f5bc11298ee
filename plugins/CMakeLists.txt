# One folder a plugin: plugins/<kind>/<id>/{CMakeLists.txt, <id>.cpp, <id>_test.cpp}.
add_subdirectory(fap_source/fap_text)
add_subdirectory(weighting/fae_bounds)
add_subdirectory(weighting/raised_cosine)
add_subdirectory(weighting/geodesic)
