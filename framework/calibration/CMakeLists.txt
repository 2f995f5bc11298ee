# calibration: FDP files, RBF interpolation (the rbf_kernel kind's interface is here), the
# calibration field, untangling, texture calibration, the built-in calibration targets.
fae_add_stage(calibration DEPENDS core mesh model
  SOURCES
    src/calibration.cpp
    src/calibration_field.cpp
    src/calibration_targets.cpp
    src/fdp.cpp
    src/feature_point_estimation.cpp
    src/point_grid.cpp
    src/rbf_interpolation.cpp
    src/texture_calibration.cpp
    src/untangle.cpp
  PRIVATE_LIBS yaml-cpp)

add_library(fae_rbf_kernel_interface INTERFACE)
add_library(fae::rbf_kernel_interface ALIAS fae_rbf_kernel_interface)
target_link_libraries(fae_rbf_kernel_interface INTERFACE fae::calibration)

if(FAE_BUILD_TESTS)
  fae_add_test(rbf_interpolation_test SOURCES tests/rbf_interpolation_test.cpp LIBS fae::calibration PLUGINS)
  # The calibration block: FDP files, the calibrator, the texture warp, the built-in targets.
  fae_add_test(calibration_test SOURCES tests/calibration_test.cpp LIBS fae::calibration PLUGINS)
endif()
fae_add_fuzz_target(fdp SOURCES tests/fuzz_fdp.cpp LIBS fae::calibration)
