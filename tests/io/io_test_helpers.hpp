// Helpers for io/ and loose-sprite tests: temporary folders, small files, ZIP archives built
// with libzip, tiny PNGs written with stb_image_write.
#pragma once

#include <stb_image_write.h>
#include <zip.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hrt::testing {

namespace fs = std::filesystem;

// A fresh folder under the system temp folder, removed with everything in it at scope exit.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "hrt-io-test-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  std::string operator/(const std::string& rel) const { return (path_ / rel).string(); }

 private:
  fs::path path_;
};

// Copies a folder to `to` with every folder 0755 and every file 0644, so that another user (an
// unprivileged child of a test run as root) can read it wherever the clone is and whatever the
// umask it was made with.
inline void copyReadableByAll(const fs::path& from, const fs::path& to) {
  fs::copy(from, to, fs::copy_options::recursive);
  fs::permissions(to, fs::perms(0755));
  for (const auto& e : fs::recursive_directory_iterator(to)) {
    fs::permissions(e.path(), e.is_directory() ? fs::perms(0755) : fs::perms(0644));
  }
}

inline void writeFile(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct ZipEntry {
  std::string name;  // a name ending in '/' adds a folder entry
  std::string data;
  bool deflate = false;
};

// Writes a ZIP archive with libzip to `path`; throws on failure.
inline void writeZip(const std::string& path, const std::vector<ZipEntry>& entries) {
  int error = 0;
  zip_t* archive = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  if (archive == nullptr) throw std::runtime_error("zip_open failed");
  for (const ZipEntry& e : entries) {
    if (!e.name.empty() && e.name.back() == '/') {
      if (zip_dir_add(archive, e.name.c_str(), ZIP_FL_ENC_UTF_8) < 0) {
        throw std::runtime_error("zip_dir_add failed: " + e.name);
      }
      continue;
    }
    // libzip copies nothing until zip_close: the data must outlive the archive (it does: entries).
    zip_source_t* src = zip_source_buffer(archive, e.data.data(), e.data.size(), 0);
    const zip_int64_t index =
        src == nullptr ? -1 : zip_file_add(archive, e.name.c_str(), src, ZIP_FL_ENC_UTF_8);
    if (index < 0) {
      zip_source_free(src);
      throw std::runtime_error("zip_file_add failed: " + e.name + ": " + zip_strerror(archive));
    }
    zip_set_file_compression(archive, static_cast<zip_uint64_t>(index),
                             e.deflate ? ZIP_CM_DEFLATE : ZIP_CM_STORE, 0);
  }
  if (zip_close(archive) != 0) {
    std::string message = zip_strerror(archive);
    zip_discard(archive);
    throw std::runtime_error("zip_close failed: " + message);
  }
}

// The same, returned as bytes (built through a temporary file).
inline std::string buildZip(const std::vector<ZipEntry>& entries) {
  TempDir dir;
  const std::string path = dir / "archive.zip";
  writeZip(path, entries);
  return readFile(path);
}

// Every file under `folder`, with names relative to it ('/'-separated, sorted), each put under
// `prefix` in the archive ("" or "Export/").
inline void zipFolder(const fs::path& folder, const std::string& path, const std::string& prefix,
                      bool deflate) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<ZipEntry> entries;
  entries.reserve(files.size());
  for (const fs::path& f : files) {
    entries.push_back({prefix + fs::relative(f, folder).generic_string(), readFile(f), deflate});
  }
  writeZip(path, entries);
}

// A width × height straight-alpha RGBA PNG, pixels row-major.
inline std::string encodeTestPng(int width, int height, const std::vector<uint8_t>& rgba) {
  std::string out;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                                   static_cast<size_t>(size));
      },
      &out, width, height, 4, rgba.data(), width * 4);
  return out;
}

// A PNG filled with one straight-alpha colour.
inline std::string solidPng(int width, int height, uint8_t r, uint8_t g, uint8_t b, uint8_t a) {
  std::vector<uint8_t> rgba(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  for (size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = r;
    rgba[i + 1] = g;
    rgba[i + 2] = b;
    rgba[i + 3] = a;
  }
  return encodeTestPng(width, height, rgba);
}

inline std::string samplesDir() { return HRT_SOURCE_DIR "/../shared/samples"; }

}  // namespace hrt::testing
