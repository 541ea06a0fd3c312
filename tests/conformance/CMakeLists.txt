# tests/conformance: conformance: poses against the reference values (../shared when present).
target_sources(hrt_tests PRIVATE conformance_test.cpp)
