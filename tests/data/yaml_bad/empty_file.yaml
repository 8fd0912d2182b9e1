# Malformed on purpose (an empty case: comments only, no keys): a test of
# tests/yaml_tests.cmake.
