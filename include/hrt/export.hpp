// What the shared libraries export (capi/hrt.h repeats the definition, to stand alone). They are built with hidden visibility
// (-fvisibility=hidden -fvisibility-inlines-hidden): only declarations marked HRT_API are
// exported, so libhrt_runtime.so and libhrt_import.so export hrt's API and nothing of what they
// are built from (stb_image, pugixml, libzip, the layers' insides). docs/packaging.md.
#pragma once

#ifndef HRT_API
#if defined(_WIN32)
#define HRT_API
#else
#define HRT_API __attribute__((visibility("default")))
#endif
#endif

// Inside hrt, the few internal functions one library calls in the other (libhrt_import is built
// over libhrt_runtime) are exported too, marked so: not part of the API, no stability promised.
#define HRT_INTERNAL_API HRT_API
