// The one-buffer image of a Project: what compiled files hold and what every Project views.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "hrt/export.hpp"
#include "hrt/error.hpp"
#include "hrt/limits.hpp"
#include "hrt/project.hpp"
#include "model/project_data.hpp"

namespace hrt::binary {

// An aligned, immutable byte buffer.
struct Image {
  std::shared_ptr<const std::byte> bytes;
  size_t size = 0;
};

// Lays the builder's arrays out as a compiled-file image and returns the Project viewing it.
HRT_INTERNAL_API Project packProject(const ProjectData& data);

// The image a Project views (for writing it to a file).
HRT_INTERNAL_API Image imageOf(const Project& project);

// Verifies an image from an untrusted source and returns the Project viewing it in place.
// `file` names the source in errors, which give the byte offset of what is wrong.
HRT_INTERNAL_API Result<Project> openImage(Image image, const std::string& file, const LoadLimits& limits);

// Allocates a zeroed buffer of `size` bytes aligned for every model type.
std::shared_ptr<std::byte> allocateImage(size_t size);

}  // namespace hrt::binary
