# tests/errors: the error catalogue (docs/errors.md) and limits (docs/limits.md).
target_sources(hrt_tests PRIVATE archive_errors_test.cpp compiled_errors_test.cpp error_codes_test.cpp image_errors_test.cpp limits_test.cpp validate_checks_test.cpp xml_errors_test.cpp)
