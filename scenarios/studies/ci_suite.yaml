# The CI scenarios as a suite: every scenarios/ci/*.yaml once, with its own seed and bounds.
#   scripts/sweep scenarios/studies/ci_suite.yaml --jobs 2      # junit.xml for CI systems
# ctest runs it shortened (`--set duration_s=3`, tests/batch/suite_test.py).
name: ci_suite
scenarios: [scenarios/ci/*.yaml]
