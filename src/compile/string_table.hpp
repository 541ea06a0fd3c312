// Builds Project::strings: every distinct string stored once.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "hrt/project.hpp"
#include "model/project_data.hpp"

namespace hrt::compile {

class StringTable {
 public:
  explicit StringTable(std::string& storage) : storage_(storage) { index_.reserve(1024); }
  StringRef add(std::string_view s) {
    auto it = index_.find(s);   // looked up as a view: no string is made for a name seen before
    if (it != index_.end()) return it->second;
    StringRef ref{static_cast<uint32_t>(storage_.size()), static_cast<uint32_t>(s.size())};
    storage_.append(s);
    index_.emplace(std::string(s), ref);
    return ref;
  }

 private:
  struct Hash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::string& storage_;
  std::unordered_map<std::string, StringRef, Hash, std::equal_to<>> index_;
};

}  // namespace hrt::compile
