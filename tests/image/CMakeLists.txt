# tests/image: the image layer.
target_sources(hrt_tests PRIVATE png_test.cpp)
