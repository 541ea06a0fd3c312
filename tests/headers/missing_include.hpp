// A header that uses std::vector without including <vector>: headers.self_check must fail on it.
#pragma once

struct MissingInclude {
  std::vector<int> values;
};
