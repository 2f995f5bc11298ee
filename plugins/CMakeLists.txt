# One folder a plugin: plugins/<kind>/<id>/{CMakeLists.txt, <id>.cpp, <id>_test.cpp}.
add_subdirectory(fap_source/fap_text)
add_subdirectory(fap_source/fba)

# rbf_kernel: the shared plumbing is rbf_kernel/rbf_kernel_plugin.hpp; rbf_kernel/testing holds
# the property checks their tests share (docs/rbf-kernels.md).
add_subdirectory(rbf_kernel/testing)
foreach(kernel
    wendland_c2 wendland_c4
    wu_c0 wu_c2 wu_c4 wu_c6
    paper_phi30 paper_phi31 paper_phi32 paper_phi33
    gaussian inverse_multiquadric multiquadric thin_plate linear cubic)
  add_subdirectory(rbf_kernel/${kernel})
endforeach()
add_subdirectory(fit/symmetry)
add_subdirectory(fit/fit_table)
add_subdirectory(weighting/fae_bounds)
add_subdirectory(weighting/raised_cosine)
add_subdirectory(weighting/geodesic)
add_subdirectory(weighting/biharmonic)

# movement: the shared plumbing is movement/movement_plugin.hpp; movement/testing holds what
# their tests share (docs/movements.md).
add_subdirectory(movement/testing)
foreach(movement
    translate_axis translate_surface rotate_rigid jaw rotate_weighted_x dilate_pupil tongue_roll)
  add_subdirectory(movement/${movement})
endforeach()
