// Builds Project::strings: every distinct string stored once.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>

#include "hrt/project.hpp"
#include "model/project_data.hpp"

namespace hrt::compile {

class StringTable {
 public:
  explicit StringTable(std::string& storage) : storage_(storage) {}
  StringRef add(std::string_view s) {
    auto it = index_.find(std::string(s));
    if (it != index_.end()) return it->second;
    StringRef ref{static_cast<uint32_t>(storage_.size()), static_cast<uint32_t>(s.size())};
    storage_.append(s);
    index_.emplace(std::string(s), ref);
    return ref;
  }

 private:
  std::string& storage_;
  std::unordered_map<std::string, StringRef> index_;
};

}  // namespace hrt::compile
