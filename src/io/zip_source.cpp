#include "io/zip_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <map>
#include <set>

#include "binary/file_reader.hpp"
#include "model/relative_path.hpp"
#include "io/zip_layout.hpp"

namespace hrt::io {

namespace {

std::string zipErrorText(zip_error_t* error) { return zip_error_strerror(error); }

struct ZipDiscard {
  void operator()(zip_t* archive) const { zip_discard(archive); }
};
struct ZipFileClose {
  void operator()(zip_file_t* file) const { zip_fclose(file); }
};

class ZipSource final : public ExportSource {
 public:
  ZipSource(std::string description, std::string bytes, const LoadLimits& limits)
      : description_(std::move(description)), bytes_(std::move(bytes)), limits_(limits) {}

  Status openFile(const std::string& path) {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* source = zip_source_file_create(path.c_str(), 0, -1, &error);
    if (source == nullptr) {
      Error e = makeError(ErrorCode::Io, description_, 0, "cannot open (" + zipErrorText(&error) + ")");
      zip_error_fini(&error);
      return e;
    }
    zip_error_fini(&error);
    return open(source);
  }

  // libzip reads bytes_ in place, so this runs once they sit in their final place (the object).
  Status openBytes() {
    zip_error_t error;
    zip_error_init(&error);
    zip_source_t* source = zip_source_buffer_create(bytes_.data(), bytes_.size(), 0, &error);
    if (source == nullptr) {
      Error e = makeError(ErrorCode::OutOfMemory, description_, 0, "cannot open (" + zipErrorText(&error) + ")");
      zip_error_fini(&error);
      return e;
    }
    zip_error_fini(&error);
    return open(source);
  }

  Result<std::string> read(const std::string& relativePath) override { return readUpTo(relativePath, SIZE_MAX); }

  Result<std::string> readHead(const std::string& relativePath, size_t bytes) override {
    return readUpTo(relativePath, bytes);
  }

  // The entry, or its first `most` bytes (inflating no further).
  Result<std::string> readUpTo(const std::string& relativePath, size_t most) {
    std::optional<std::string> rel = model::normalizeRelativePath(relativePath);
    if (!rel) return makeError(ErrorCode::InvalidArgument, relativePath, 0, "path is absolute or contains '..'; refused");
    if (rel->empty()) return makeError(ErrorCode::InvalidArgument, relativePath, 0, "not a file name");
    auto it = files_.find(*rel);
    if (it == files_.end()) return makeError(ErrorCode::NotFound, *rel, 0, "file not found in " + description_);

    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(archive_.get(), it->second, 0, &st) != 0) return entryError(*rel);
    const uint64_t declared = (st.valid & ZIP_STAT_SIZE) ? st.size : 0;
    if (declared > limits_.maxFileBytes) return tooLarge(*rel, declared);
    if (totalRead_ + declared > limits_.maxTotalBytes) return totalTooLarge(*rel);

    std::unique_ptr<zip_file_t, ZipFileClose> file(zip_fopen_index(archive_.get(), it->second, 0));
    if (!file) return entryError(*rel);
    // The declared size is only a hint: read at most one byte past the cap, whatever the
    // archive claims (a hostile deflate stream can inflate far beyond it).
    std::string bytes;
    // On 32-bit targets (WebAssembly) size_t is narrower than the declared size: never reserve
    // more than a string can hold (the read below fails cleanly on allocation instead).
    bytes.reserve(static_cast<size_t>(std::min<uint64_t>({declared, uint64_t{most}, bytes.max_size()})));
    char buffer[64 * 1024];
    while (bytes.size() <= limits_.maxFileBytes && bytes.size() < most) {
      const zip_int64_t n =
          zip_fread(file.get(), buffer, std::min<uint64_t>(sizeof buffer, uint64_t{most} - bytes.size()));
      if (n < 0) {
        return makeError(ErrorCode::Corrupt, *rel, 0,
                         "cannot read archive entry in " + description_ + " (" +
                             zip_file_strerror(file.get()) + ")" + whereIs(it->second));
      }
      if (n == 0) break;
      bytes.append(buffer, static_cast<size_t>(n));
    }
    if (bytes.size() > limits_.maxFileBytes) return tooLarge(*rel, bytes.size());
    if (totalRead_ + bytes.size() > limits_.maxTotalBytes) return totalTooLarge(*rel);
    totalRead_ += bytes.size();
    return bytes;
  }

  bool exists(const std::string& relativePath) const override {
    std::optional<std::string> rel = model::normalizeRelativePath(relativePath);
    return rel && files_.count(*rel) != 0;
  }

  std::vector<std::string> listFiles(const std::string& relativeDir) const override {
    return children(files_, relativeDir);
  }

  std::vector<std::string> listDirs(const std::string& relativeDir) const override {
    return children(dirs_, relativeDir);
  }

  const std::string& description() const override { return description_; }

 private:
  // Takes ownership of `source` (libzip frees it with the archive, or here on failure).
  Status open(zip_source_t* source) {
    zip_error_t error;
    zip_error_init(&error);
    zip_t* archive = zip_open_from_source(source, ZIP_RDONLY, &error);
    if (archive == nullptr) {
      zip_source_free(source);
      const bool notZip = zip_error_code_zip(&error) == ZIP_ER_NOZIP;
      const uint64_t size = archiveSize();
      Error e = makeError(ErrorCode::Corrupt, description_, 0, "");
      if (notZip) {
        // libzip finds no end-of-central-directory record: the end of the file is what is missing.
        e.where.offset = static_cast<int64_t>(size);
        e.message = "not a ZIP archive, or truncated: no end-of-central-directory record before byte " +
                    std::to_string(size) + " (" + zipErrorText(&error) + ")";
      } else {
        const std::optional<uint64_t> end = findEndOfCentralDirectory(size, bytesReader());
        e.where.offset = end ? static_cast<int64_t>(*end) : -1;
        e.message = "cannot open ZIP archive" +
                    (end ? ": damaged central directory (its end record is at byte " + std::to_string(*end) + ")"
                         : std::string()) +
                    " (" + zipErrorText(&error) + ")";
      }
      zip_error_fini(&error);
      return e;
    }
    zip_error_fini(&error);
    archive_.reset(archive);
    return index();
  }

  // Reads the central directory once: validates every name, finds where stage.xml is, and
  // builds the file and folder tables the queries use.
  Status index() {
    const zip_int64_t count = zip_get_num_entries(archive_.get(), 0);
    if (count < 0 || static_cast<uint64_t>(count) > limits_.maxArchiveEntries) {
      return makeError(ErrorCode::Limit, description_, 0,
                       "archive has " + std::to_string(count) +
                           " entries, more than the limit of " +
                           std::to_string(limits_.maxArchiveEntries));
    }
    std::map<std::string, zip_uint64_t> all;  // normalised name → index, files only
    for (zip_uint64_t i = 0; i < static_cast<zip_uint64_t>(count); ++i) {
      const char* rawName = zip_get_name(archive_.get(), i, 0);
      if (rawName == nullptr) {
        return makeError(ErrorCode::Corrupt,
            description_, 0,
            "cannot read entry " + std::to_string(i) + " (" + zip_strerror(archive_.get()) + ")");
      }
      const std::string raw = rawName;
      std::optional<std::string> name = model::normalizeRelativePath(raw);
      if (!name) {
        return makeError(ErrorCode::Unsupported, description_, 0,
                         "archive entry '" + raw + "' has an absolute path or a '..' component; refused" +
                             whereIs(i));
      }
      const bool isDir = !raw.empty() && (raw.back() == '/' || raw.back() == '\\');
      if (isDir || name->empty()) continue;
      if (!all.emplace(*name, i).second) {
        return makeError(ErrorCode::Unsupported, description_, 0, "archive holds '" + *name + "' twice; refused" + whereIs(i));
      }
    }

    std::string prefix;
    if (all.count("stage.xml") == 0) {
      std::vector<std::string> roots;
      for (const auto& entry : all) {
        const size_t slash = entry.first.find('/');
        if (slash != std::string::npos &&
            entry.first.compare(slash, std::string::npos, "/stage.xml") == 0) {
          roots.push_back(entry.first.substr(0, slash + 1));
        }
      }
      if (roots.size() > 1) {
        return makeError(ErrorCode::Unsupported, description_, 0,
                         "archive holds several exports (" + roots[0] + "stage.xml, " + roots[1] +
                             "stage.xml, ...); expected one");
      }
      if (roots.size() == 1) prefix = roots[0];
    }

    for (const auto& entry : all) {
      if (entry.first.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string rel = entry.first.substr(prefix.size());
      // The queries must reach every file listed. The name is normalised already, so only a drive
      // letter can tell them apart: "Manhole/C:x" is fine as an archive name, but inside the export
      // it is "C:x", refused as a top-level "C:x" is.
      if (model::normalizeRelativePath(rel) != rel) {
        return makeError(ErrorCode::Unsupported, description_, 0,
                         "archive entry '" + entry.first + "' is '" + rel +
                             "' inside the export, which starts with a drive letter; refused" + whereIs(entry.second));
      }
      files_.emplace(rel, entry.second);
      // Folders are implied by file paths (archives need not have folder entries).
      for (size_t slash = rel.find('/'); slash != std::string::npos;
           slash = rel.find('/', slash + 1)) {
        dirs_.insert(rel.substr(0, slash));
      }
    }
    return {};
  }

  // Names directly inside `dir`: the tables are sorted, so they form one run from the prefix.
  template <class Table>
  static std::vector<std::string> children(const Table& table, const std::string& dir) {
    std::vector<std::string> out;
    std::optional<std::string> d = model::normalizeRelativePath(dir);
    if (!d) return out;
    const std::string prefix = d->empty() ? std::string() : *d + '/';
    for (auto it = table.lower_bound(prefix); it != table.end(); ++it) {
      const std::string& path = keyOf(*it);
      if (path.compare(0, prefix.size(), prefix) != 0) break;
      if (path.find('/', prefix.size()) == std::string::npos)
        out.push_back(path.substr(prefix.size()));
    }
    return out;
  }
  static const std::string& keyOf(const std::string& key) { return key; }
  static const std::string& keyOf(const std::pair<const std::string, zip_uint64_t>& entry) {
    return entry.first;
  }

  Error entryError(const std::string& rel) const {
    return makeError(ErrorCode::Corrupt, rel, 0,
                     "cannot open archive entry in " + description_ + " (" + zip_strerror(archive_.get()) + ")" +
                         whereIs(files_.at(rel)));
  }

  // ", entry at byte N of ARCHIVE": where the damaged entry's local header is, when the central
  // directory says so.
  std::string whereIs(zip_uint64_t index) const {
    const std::optional<uint64_t> at = localHeaderOffset(archiveSize(), bytesReader(), index);
    return at ? "; the entry starts at byte " + std::to_string(*at) + " of the archive" : std::string();
  }

  uint64_t archiveSize() const {
    if (!bytes_.empty()) return bytes_.size();
    struct stat st {};
    return ::stat(description_.c_str(), &st) == 0 ? static_cast<uint64_t>(st.st_size) : 0;
  }

  // The archive's raw bytes, from memory or from the file (only used on error paths).
  ZipBytes bytesReader() const {
    return [this](uint64_t offset, size_t count) -> std::string {
      if (!bytes_.empty()) return offset < bytes_.size() ? bytes_.substr(offset, count) : std::string();
      std::string out(count, '\0');
      const int fd = ::open(description_.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) return {};
      size_t got = 0;
      while (got < count) {
        const ssize_t n = ::pread(fd, out.data() + got, count - got, static_cast<off_t>(offset + got));
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        got += static_cast<size_t>(n);
      }
      ::close(fd);
      out.resize(got);
      return out;
    };
  }

  Error tooLarge(const std::string& rel, uint64_t size) const {
    return makeError(ErrorCode::Limit, rel, 0,
                     "archive entry is " + std::to_string(size) +
                         " bytes, more than the limit of " + std::to_string(limits_.maxFileBytes));
  }

  Error totalTooLarge(const std::string& rel) const {
    return makeError(ErrorCode::Limit, rel, 0,
                     "reading it would pass the limit of " + std::to_string(limits_.maxTotalBytes) +
                         " bytes read from one export");
  }

  std::string description_;
  std::string bytes_;  // archive bytes when opened from memory; libzip reads them in place
  LoadLimits limits_;
  std::unique_ptr<zip_t, ZipDiscard> archive_;
  std::map<std::string, zip_uint64_t> files_;  // export-relative path → entry index
  std::set<std::string> dirs_;                 // export-relative folder paths
  uint64_t totalRead_ = 0;
};

constexpr uintmax_t kInMemoryArchiveBytes = 64ull << 20;

}  // namespace

bool looksLikeZip(std::string_view firstBytes) {
  return firstBytes.substr(0, 4) == std::string_view("PK\x03\x04", 4) ||
         firstBytes.substr(0, 4) == std::string_view("PK\x05\x06", 4);
}

Result<std::unique_ptr<ExportSource>> openZipFile(const std::string& path,
                                                  const LoadLimits& limits) {
  // Archives of ordinary size are read in one go: libzip's file source seeks, reads and stats the
  // file again for every entry it opens, which made a .tbg of 360 loose sprites cost 4× one of 90.
  std::error_code ec;
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size <= kInMemoryArchiveBytes && size <= limits.maxTotalBytes) {
    Result<std::string> bytes = binary::readFileBytes(path, path, kInMemoryArchiveBytes);
    if (bytes && looksLikeZip(*bytes)) return openZipMemory(std::move(*bytes), path, limits);
  }
  auto zip = std::make_unique<ZipSource>(path, std::string(), limits);
  if (Status s = zip->openFile(path); !s) return s.error();
  return std::unique_ptr<ExportSource>(std::move(zip));
}

Result<std::unique_ptr<ExportSource>> openZipMemory(std::string bytes, const std::string& name,
                                                    const LoadLimits& limits) {
  // libzip takes zero bytes for an empty archive; an export never is one.
  if (!looksLikeZip(bytes)) return makeError(ErrorCode::Unsupported, name, 0, "not a ZIP archive (no PK signature)");
  auto zip = std::make_unique<ZipSource>(name, std::move(bytes), limits);
  if (Status s = zip->openBytes(); !s) return s.error();
  return std::unique_ptr<ExportSource>(std::move(zip));
}

}  // namespace hrt::io
