# Needs munged, slurmctld and slurmd (Debian slurm-wlm, munge); the script starts and stops its own
# one-node cluster on localhost.
add_test(NAME slurm_backend_matches_local
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_backend.sh $<TARGET_FILE:omtscan>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep_fake.yaml
          ${PROJECT_BINARY_DIR}/tests/experiments/fake_scan_wrapper.sh)
set_tests_properties(slurm_backend_matches_local PROPERTIES
  LABELS slurm TIMEOUT 600
  ENVIRONMENT "OMTSCAN_CONFIG_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data")
