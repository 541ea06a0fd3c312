# tests/viewer: hrt-viewer under Xvfb (skipped without it).
target_sources(hrt_tests PRIVATE viewer_screenshot_test.cpp viewer_ui_test.cpp)
