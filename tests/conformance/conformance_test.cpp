// Conformance: hrt against the values the Toon Boom Harmony Game SDK 14.0 core computed on the
// sample exports (../shared/conformance, schema in its README.md; docs/conformance.md here).
//
//  * Conformance/ConformanceClip.MatchesReference/<export>_<clip>: one test per reference clip
//    file. The clip is evaluated by hrt::report::poseReport at the reference's frames (in its
//    order: bone weights depend on it) and resolution, and every value is compared with a fixed
//    tolerance: draw list, matrices, z, opacity, masks, skinned meshes, node matrices, bones and
//    locators.
//    Loose-sprite exports, whose reference draws are null (the SDK cannot draw them), have their
//    draws compared with ../shared/conformance-loose instead: the draws Toon Boom's .tbg importer
//    would make from the reference's node matrices (count, order, node, sprite, z, matrix, quad
//    size, and opacity where it is a number; masks and meshes are not modelled there).
//  * Conformance/ConformanceCurves.MatchReference/<export>: every timed value of animation.xml,
//    sampled with hrt::evaluateCurve / evaluateCurve3.
//
// Each test prints one line with the largest error of each kind; the run ends with a summary over
// every clip and curve file that ran in this process (set HRT_CONFORMANCE_VERBOSE=1 to also print,
// per clip, where each largest error occurred). The only exclusion is the SDK's props parser bug,
// see PropsQuirk below. Tolerances are fixed here and must not be loosened to make a test pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "hrt/project.hpp"
#include "report/pose_report.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// ---- tolerances (docs/conformance.md) ---------------------------------------------------------

constexpr double kTolLength = 1e-6;
constexpr double kTolZ = 1e-9;
constexpr double kTolLinear = 1e-4;        // matrix a, b, c, d
constexpr double kTolTranslation = 1e-3;   // matrix tx, ty
constexpr double kTolOpacity = 1e-6;
constexpr double kTolMesh = 1e-2;          // skinned vertex x, y
constexpr double kTolNodeWorld = 1e-3;     // all six entries
constexpr double kTolBone = 1e-3;
constexpr double kTolLocator = 1e-3;
constexpr double kTolCurve = 1e-4;         // relative for |reference| > 1
constexpr int kMeshStep = 4;
constexpr uint64_t kMaxReportedFailures = 20;   // per test; the rest are only counted

// ---- where the data is ------------------------------------------------------------------------

fs::path conformanceDir() { return fs::path(HRT_SOURCE_DIR) / ".." / "shared" / "conformance"; }
fs::path samplesDir() { return fs::path(HRT_SOURCE_DIR) / ".." / "shared" / "samples"; }
fs::path looseDir() { return fs::path(HRT_SOURCE_DIR) / ".." / "shared" / "conformance-loose"; }

bool dataPresent() { return fs::is_directory(conformanceDir()) && fs::is_directory(samplesDir()); }

std::string skipMessage() {
  return (fs::is_directory(conformanceDir()) ? samplesDir() : conformanceDir()).lexically_normal().string() +
         " not found: conformance tests skipped";
}

std::string readWholeFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// gtest parameter names: letters, digits and '_' only.
std::string sanitize(std::string_view s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    out += ok ? c : '_';
  }
  return out;
}

std::vector<fs::path> exportFolders() {
  std::vector<fs::path> out;
  if (!dataPresent()) return out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(conformanceDir(), ec)) {
    if (entry.is_directory()) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// One reference clip file. An empty exportName is the placeholder used when the data is absent.
struct ClipCase {
  std::string exportName;
  std::string clipName;   // file name without ".json" (may end with a space)
  fs::path file;
};

void PrintTo(const ClipCase& c, std::ostream* os) {
  *os << (c.exportName.empty() ? std::string("(no reference data)") : c.exportName + "/" + c.clipName);
}

std::vector<ClipCase> clipCases() {
  std::vector<ClipCase> out;
  for (const fs::path& folder : exportFolders()) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      const fs::path& p = entry.path();
      if (entry.is_regular_file() && p.extension() == ".json" && p.filename() != "curves.json") files.push_back(p);
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) out.push_back({folder.filename().string(), f.stem().string(), f});
  }
  if (out.empty()) out.push_back({});
  return out;
}

std::vector<std::string> curveCases() {
  std::vector<std::string> out;
  for (const fs::path& folder : exportFolders()) {
    if (fs::is_regular_file(folder / "curves.json")) out.push_back(folder.filename().string());
  }
  if (out.empty()) out.emplace_back();
  return out;
}

// Each export is loaded once per process.
const Project* loadExport(const std::string& name, std::string& error) {
  static std::map<std::string, std::shared_ptr<const Project>> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second.get();
  Result<LoadedProject> loaded = loadProject((samplesDir() / name).string());
  if (!loaded) {
    error = loaded.error().toString();
    return nullptr;
  }
  return cache.emplace(name, loaded->project).first->second.get();
}

std::optional<json> parseFile(const fs::path& path, std::string& error) {
  const std::string text = readWholeFile(path);
  json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    error = path.string() + ": not valid JSON";
    return std::nullopt;
  }
  return j;
}

// ---- error bookkeeping ------------------------------------------------------------------------

enum Kind : int { kZ, kLinear, kTranslation, kOpacity, kMesh, kMatte, kNodeWorld, kBone, kLocator, kCurve, kKindCount };
constexpr const char* kKindName[kKindCount] = {"z",   "matrix linear", "translation", "opacity", "mesh",
                                               "matte", "node world",  "bone",        "locator", "curves"};
constexpr const char* kKindShort[kKindCount] = {"z",     "lin",   "tr",   "op",  "mesh",
                                                "matte", "world", "bone", "loc", "curve"};

struct MaxError {
  double value = 0;
  std::string where;   // of the largest error (the first value compared while all are 0)
  uint64_t count = 0;  // values compared

  void merge(const MaxError& o) {
    if (o.count == 0) return;
    if (count == 0 || o.value > value) {
      value = o.value;
      where = o.where;
    }
    count += o.count;
  }
};

struct Stats {
  std::array<MaxError, kKindCount> max;
  uint64_t failures = 0;
};

std::string fmt(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string shortFmt(double v) {
  if (v == 0) return "0";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

// Collects the comparisons of one test: reports the first kMaxReportedFailures failures with their
// context and keeps the largest error of each kind.
class Checker {
 public:
  explicit Checker(std::string label) : label_(std::move(label)) {}

  void setFrame(double frame) {
    frame_ = frame;
    hasFrame_ = true;
  }
  void clearFrame() { hasFrame_ = false; }

  std::string location(const std::string& what) const {
    std::string s = label_;
    if (hasFrame_) s += " frame " + fmt(frame_);
    if (!what.empty()) s += ": " + what;
    return s;
  }

  // A failure with its context; `what` is a callable returning the field description.
  template <class What>
  void fail(What&& what, const std::string& detail) {
    ++stats_.failures;
    if (stats_.failures <= kMaxReportedFailures) ADD_FAILURE() << location(what()) << ": " << detail;
  }

  // |actual − expected| (divided by max(1, |expected|) when `relative`) must be ≤ tol.
  template <class What>
  void number(Kind kind, double expected, double actual, double tol, What&& what, bool relative = false) {
    double err = std::fabs(actual - expected);
    if (relative) err /= std::max(1.0, std::fabs(expected));
    if (!(err <= tol)) {   // also catches NaN
      fail(what, "expected " + fmt(expected) + ", actual " + fmt(actual) + " (" + (relative ? "relative " : "") +
                     "error " + fmt(err) + " > " + fmt(tol) + ")");
    }
    MaxError& m = stats_.max[kind];
    if (m.count == 0 || err > m.value) {
      m.value = std::isnan(err) ? HUGE_VAL : err;
      m.where = location(what());
    }
    ++m.count;
  }

  // JSON numbers; null (non-finite) only equals null.
  template <class What>
  void number(Kind kind, const json& expected, const json& actual, double tol, What&& what, bool relative = false) {
    if (expected.is_number() && actual.is_number()) {
      number(kind, expected.get<double>(), actual.get<double>(), tol, what, relative);
    } else if (!(expected.is_null() && actual.is_null())) {
      fail(what, "expected " + expected.dump() + ", actual " + actual.dump());
    }
  }

  template <class What>
  bool same(const json& expected, const json& actual, What&& what) {
    if (expected == actual) return true;
    fail(what, "expected " + expected.dump() + ", actual " + actual.dump());
    return false;
  }

  // Numeric arrays of `n` entries; false (after reporting) when either is not one.
  template <class What>
  bool arrays(const json& expected, const json& actual, size_t n, What&& what) {
    auto ok = [n](const json& j) { return j.is_array() && (n == 0 || j.size() == n); };
    if (ok(expected) && ok(actual) && expected.size() == actual.size()) return true;
    fail(what, "expected array " + expected.dump().substr(0, 200) + ", actual " + actual.dump().substr(0, 200));
    return false;
  }

  const Stats& stats() const { return stats_; }

  // Call once at the end: mentions the failures that were not reported one by one.
  void finish() {
    if (stats_.failures > kMaxReportedFailures) {
      ADD_FAILURE() << label_ << ": " << stats_.failures - kMaxReportedFailures << " more failures not shown ("
                    << stats_.failures << " in all)";
    }
  }

 private:
  std::string label_;
  double frame_ = 0;
  bool hasFrame_ = false;
  Stats stats_;
};

// Results of every conformance test that ran in this process, printed at the end.
struct Registry {
  std::vector<std::pair<std::string, Stats>> clips;
  std::vector<std::pair<std::string, Stats>> curves;
};
Registry& registry() {
  static Registry r;
  return r;
}

bool verbose() {
  const char* v = std::getenv("HRT_CONFORMANCE_VERBOSE");
  return v && *v && std::string_view(v) != "0";
}

std::string maxLine(const Stats& s, bool curvesOnly) {
  std::string line;
  for (int k = 0; k < kKindCount; ++k) {
    if ((k == kCurve) != curvesOnly) continue;
    if (!line.empty()) line += ' ';
    line += std::string(kKindShort[k]) + '=' + (s.max[k].count ? shortFmt(s.max[k].value) : "-");
  }
  return line;
}

void printStats(const std::string& label, const Stats& s, bool curvesOnly, const std::string& note = "") {
  std::printf("[conformance] %-58s %s%s%s\n", label.c_str(), maxLine(s, curvesOnly).c_str(),
              s.failures ? ("  FAILURES " + std::to_string(s.failures)).c_str() : "", note.c_str());
  if (verbose()) {
    for (int k = 0; k < kKindCount; ++k) {
      const MaxError& m = s.max[k];
      if (m.count && m.value > 0) {
        std::printf("[conformance]     max %-13s %-10s at %s\n", kKindName[k], fmt(m.value).c_str(), m.where.c_str());
      }
    }
  }
  std::fflush(stdout);
}

void recordProperties(const Stats& s) {
  for (int k = 0; k < kKindCount; ++k) {
    const MaxError& m = s.max[k];
    if (m.count == 0) continue;
    ::testing::Test::RecordProperty(std::string("max_") + kKindShort[k],
                                    fmt(m.value) + (m.value > 0 ? " at " + m.where : ""));
  }
}

class SummaryEnvironment : public ::testing::Environment {
 public:
  void TearDown() override {
    const Registry& r = registry();
    if (r.clips.empty() && r.curves.empty()) return;
    Stats total;
    uint64_t failedTests = 0;
    for (const auto* list : {&r.clips, &r.curves}) {
      for (const auto& [name, s] : *list) {
        for (int k = 0; k < kKindCount; ++k) total.max[k].merge(s.max[k]);
        total.failures += s.failures;
        failedTests += s.failures ? 1 : 0;
      }
    }
    std::string line;
    for (int k = 0; k < kKindCount; ++k) {
      if (!line.empty()) line += ' ';
      line += std::string(kKindShort[k]) + '=' + (total.max[k].count ? shortFmt(total.max[k].value) : "-");
    }
    std::printf("[conformance] TOTAL %zu clip files, %zu curve files: %s; %" PRIu64 " failures in %" PRIu64
                " files\n",
                r.clips.size(), r.curves.size(), line.c_str(), total.failures, failedTests);
    for (int k = 0; k < kKindCount; ++k) {
      const MaxError& m = total.max[k];
      if (m.count == 0) continue;
      std::printf("[conformance]   %-13s max %-12s over %9" PRIu64 " values%s%s\n", kKindName[k], fmt(m.value).c_str(),
                  m.count, m.value > 0 ? "  at " : "", m.value > 0 ? m.where.c_str() : "");
    }
    std::fflush(stdout);
  }
};

[[maybe_unused]] ::testing::Environment* const kSummaryEnvironment =
    ::testing::AddGlobalTestEnvironment(new SummaryEnvironment);

// ---- JSON access ------------------------------------------------------------------------------

const json kNull;

const json& field(const json& obj, const char* key) {
  if (!obj.is_object()) return kNull;
  auto it = obj.find(key);
  return it == obj.end() ? kNull : *it;
}

std::string text(const json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

std::string suffix(const char* f) { return *f ? std::string(" ") + f : std::string(); }

// ---- the props parser quirk -------------------------------------------------------------------
//
// Known reference bug, excluded on purpose (reference-behaviour.md §9 "Parser quirk"; conformance
// README "Quirks"): the SDK's stage parser leaves clip mode only at </stage>, not at </props>, so
// a <props> clip that is followed by a <stage> also receives that stage's <play> (in
// perry_gamesdk_sprites_props: every *_Props clip but the last gets the next stage's "Top" tree).
// Its reference then has two plays: node and bone keys are "<play>/<node>", its length is the
// larger of the two trees' and its locators were searched in both. hrt does what a user expects: a
// props clip holds only its own <prop>s, so it has one play and unprefixed keys.
//
// For exactly those clips (kind "props", a stage clip follows in stage.xml, and the reference
// shows the two plays: the prop's and the next stage's first play) the test
//  * checks hrt's length equals the max over hrt's own exposures and is ≤ the reference's;
//  * compares only the reference entries of the prop's play ("<prop play>/" keys, prefix removed;
//    draws whose play is the prop's) against hrt's; the second play's nodes and bones are skipped;
//  * compares only the locators hrt lists (each must be in the reference).
// Everything compared is compared with the normal tolerances.
struct PropsQuirk {
  bool active = false;
  std::string propPlay;    // the props clip's own (only) play
  std::string extraPlay;   // the following stage's play the SDK adds
};

// Length of a clip from hrt's own exposures: max of frame + repeat − 1 (reference §1).
double ownLength(const Project& p, const Clip& clip) {
  double length = 0;
  for (Index pl = clip.plays.first; pl < clip.plays.end(); ++pl) {
    const Binding& b = p.bindings[p.plays[pl].binding];
    if (b.skeleton == kNoIndex) continue;
    for (Index n = 0; n < p.skeletons[b.skeleton].nodes.count; ++n) {
      const Range r = p.nodeDrawings[b.drawingOfNode + n];
      for (Index e = r.first; e < r.end(); ++e) {
        length = std::max(length, static_cast<double>(p.exposures[e].frame) + p.exposures[e].repeat - 1);
      }
    }
  }
  return length;
}

// Empty when the quirk does not apply; an error message when it should apply but the reference
// does not show it (the exclusion would then be stale).
PropsQuirk detectPropsQuirk(const Project& p, Index clipIndex, const json& ref, std::string& error) {
  PropsQuirk q;
  const Clip& clip = p.clips[clipIndex];
  if (clip.kind != ClipKind::Props || ref.value("kind", "") != "props") return q;
  Index nextStage = kNoIndex;
  for (Index c = clipIndex + 1; c < p.clips.size() && nextStage == kNoIndex; ++c) {
    if (p.clips[c].kind == ClipKind::Stage) nextStage = c;
  }
  if (nextStage == kNoIndex) return q;   // the last props clip: the SDK loads it correctly
  if (clip.plays.count != 1 || p.clips[nextStage].plays.count == 0) {
    error = "props parser quirk: expected one play in hrt's clip and a play in the next stage";
    return q;
  }
  q.propPlay = std::string(p.str(p.plays[clip.plays.first].name));
  q.extraPlay = std::string(p.str(p.plays[p.clips[nextStage].plays.first].name));
  const json& frames = field(ref, "frames");
  bool sawProp = false, sawExtra = false, sawOther = false;
  const json& nodes = frames.is_array() && !frames.empty() ? field(frames[0], "nodes") : kNull;
  if (nodes.is_object()) {
    for (auto it = nodes.begin(); it != nodes.end(); ++it) {
      const std::string& key = it.key();
      if (key.rfind(q.propPlay + "/", 0) == 0) {
        sawProp = true;
      } else if (key.rfind(q.extraPlay + "/", 0) == 0) {
        sawExtra = true;
      } else {
        sawOther = true;
      }
    }
  }
  if (!sawProp || !sawExtra || sawOther) {
    error = "props parser quirk expected (a stage follows this props clip) but the reference does not show "
            "exactly the plays '" + q.propPlay + "' and '" + q.extraPlay + "'";
    return q;
  }
  q.active = true;
  return q;
}

// ---- clip comparison --------------------------------------------------------------------------

// [a,b,c,d,tx,ty]: linear part and translation with their tolerances.
template <class What>
void compareMatrix(Checker& ck, const json& e, const json& a, Kind linear, Kind translation, What&& what) {
  if (!ck.arrays(e, a, 6, what)) return;
  for (size_t i = 0; i < 6; ++i) {
    const bool lin = i < 4;
    ck.number(lin ? linear : translation, e[i], a[i], lin ? kTolLinear : kTolTranslation,
              [&] { return what() + "[" + std::to_string(i) + "]"; });
  }
}

template <class What>
void comparePoints(Checker& ck, Kind kind, const json& e, const json& a, size_t n, double tol, What&& what) {
  if (!ck.arrays(e, a, n, what)) return;
  for (size_t i = 0; i < e.size(); ++i) {
    ck.number(kind, e[i], a[i], tol, [&] { return what() + "[" + std::to_string(i) + "]"; });
  }
}

std::string drawId(const json& d) { return text(field(d, "node")) + "/" + text(field(d, "sprite")); }

// `loose`: refDraws come from ../shared/conformance-loose (no masks or meshes, the quad's size,
// opacity null where the reference sampled no value).
void compareDraws(Checker& ck, const json& refDraws, const json& hrtDraws, const PropsQuirk& quirk,
                  bool loose) {
  if (!refDraws.is_array() || !hrtDraws.is_array()) {
    ck.fail([] { return std::string("draws"); }, "expected an array, actual " + hrtDraws.dump().substr(0, 100));
    return;
  }
  std::vector<const json*> expected;
  for (const json& d : refDraws) {
    if (!quirk.active || field(d, "play") == quirk.propPlay) expected.push_back(&d);
  }
  // Same (node, sprite) sequence; on the first difference, report both lists and stop.
  const size_t n = std::min(expected.size(), hrtDraws.size());
  size_t diverge = n;
  for (size_t i = 0; i < n && diverge == n; ++i) {
    if (field(*expected[i], "node") != field(hrtDraws[i], "node") ||
        field(*expected[i], "sprite") != field(hrtDraws[i], "sprite")) {
      diverge = i;
    }
  }
  if (diverge < n || expected.size() != hrtDraws.size()) {
    std::string e, a;
    for (size_t i = diverge; i < std::min(expected.size(), diverge + 4); ++i) e += " " + drawId(*expected[i]);
    for (size_t i = diverge; i < std::min(hrtDraws.size(), diverge + 4); ++i) a += " " + drawId(hrtDraws[i]);
    ck.fail([&] { return "draw list"; },
            std::to_string(expected.size()) + " draws expected, " + std::to_string(hrtDraws.size()) +
                " actual; first difference at draw " + std::to_string(diverge) + ": expected" +
                (e.empty() ? " (end)" : e) + " …, actual" + (a.empty() ? " (end)" : a) + " …");
    return;
  }
  for (size_t i = 0; i < n; ++i) {
    const json& e = *expected[i];
    const json& a = hrtDraws[i];
    auto what = [&](const char* f) {
      return [&, f] { return "draw " + std::to_string(i) + " (" + drawId(e) + ") " + f; };
    };
    if (!quirk.active) ck.same(field(e, "play"), field(a, "play"), what("play"));
    ck.number(kZ, field(e, "z"), field(a, "z"), kTolZ, what("z"));
    compareMatrix(ck, field(e, "matrix"), field(a, "matrix"), kLinear, kTranslation, what("matrix"));
    if (loose) {
      if (field(e, "opacity").is_number()) {
        ck.number(kOpacity, field(e, "opacity"), field(a, "opacity"), kTolOpacity, what("opacity"));
      }
      ck.same(field(e, "w"), field(a, "w"), what("w"));
      ck.same(field(e, "h"), field(a, "h"), what("h"));
      continue;
    }
    ck.number(kOpacity, field(e, "opacity"), field(a, "opacity"), kTolOpacity, what("opacity"));

    const json& em = field(e, "mask");
    const json& am = field(a, "mask");
    if (em.is_null() != am.is_null()) {
      ck.fail(what("mask"), "expected " + em.dump() + ", actual " + am.dump());
    } else if (!em.is_null()) {
      ck.same(field(em, "mode"), field(am, "mode"), what("mask.mode"));
      ck.same(field(em, "matteNode"), field(am, "matteNode"), what("mask.matteNode"));
      ck.same(field(em, "matteSprite"), field(am, "matteSprite"), what("mask.matteSprite"));
      compareMatrix(ck, field(em, "matteMatrix"), field(am, "matteMatrix"), kMatte, kMatte, what("mask.matteMatrix"));
    }

    const json& eg = field(e, "mesh");
    const json& ag = field(a, "mesh");
    if (eg.is_null() != ag.is_null()) {
      ck.fail(what("mesh"), std::string("expected ") + (eg.is_null() ? "no mesh" : "a mesh") + ", actual " +
                                (ag.is_null() ? "no mesh" : "a mesh"));
    } else if (!eg.is_null()) {
      const bool sameGrid = ck.same(field(eg, "cols"), field(ag, "cols"), what("mesh.cols")) &&
                            ck.same(field(eg, "rows"), field(ag, "rows"), what("mesh.rows"));
      if (sameGrid) comparePoints(ck, kMesh, field(eg, "xy"), field(ag, "xy"), 0, kTolMesh, what("mesh.xy"));
    }
  }
}

// Reference key for an hrt key: unchanged, or the prop play's prefix under the quirk. Returns false
// for reference keys the quirk skips.
bool mapKey(const PropsQuirk& quirk, std::string_view refKey, std::string_view& hrtKey) {
  hrtKey = refKey;
  if (!quirk.active) return true;
  const std::string prefix = quirk.propPlay + "/";
  if (refKey.substr(0, prefix.size()) != prefix) return false;   // the extra play's entries
  hrtKey = refKey.substr(prefix.size());
  return true;
}

void compareNodes(Checker& ck, const json& refNodes, const json& hrtNodes, const PropsQuirk& quirk) {
  if (!refNodes.is_object() || !hrtNodes.is_object()) {
    ck.fail([] { return std::string("nodes"); }, "expected an object");
    return;
  }
  for (auto entry = refNodes.begin(); entry != refNodes.end(); ++entry) {
    const std::string& key = entry.key();
    const json& e = entry.value();
    std::string_view hrtKey;
    if (!mapKey(quirk, key, hrtKey)) continue;
    const auto it = hrtNodes.find(std::string(hrtKey));
    auto what = [&](const char* f) { return [&, f] { return "node '" + key + "'" + suffix(f); }; };
    if (it == hrtNodes.end()) {
      ck.fail(what(""), "missing from hrt's nodes");
      continue;
    }
    comparePoints(ck, kNodeWorld, field(e, "world"), field(*it, "world"), 6, kTolNodeWorld, what("world"));
    ck.number(kZ, field(e, "z"), field(*it, "z"), kTolZ, what("z"));
  }
}

void compareBones(Checker& ck, const json& refBones, const json& hrtBones, const PropsQuirk& quirk) {
  if (!refBones.is_array() || !hrtBones.is_array()) {
    ck.fail([] { return std::string("bones"); }, "expected an array");
    return;
  }
  std::vector<std::pair<const json*, std::string>> expected;   // bone, hrt node name
  for (const json& b : refBones) {
    const std::string name = text(field(b, "node"));
    std::string_view hrtKey;
    if (mapKey(quirk, name, hrtKey)) expected.emplace_back(&b, std::string(hrtKey));
  }
  bool sameList = expected.size() == hrtBones.size();
  for (size_t i = 0; sameList && i < expected.size(); ++i) sameList = text(field(hrtBones[i], "node")) == expected[i].second;
  if (!sameList) {
    std::string e, a;
    for (const auto& [b, name] : expected) e += " " + name;
    for (const json& b : hrtBones) a += " " + text(field(b, "node"));
    ck.fail([] { return std::string("bones"); }, std::to_string(expected.size()) + " bones expected:" +
                                                     e.substr(0, 400) + "; actual " + std::to_string(hrtBones.size()) +
                                                     ":" + a.substr(0, 400));
    return;
  }
  static constexpr const char* kPoints[] = {"restStart", "restEnd", "deformStart", "deformEnd"};
  for (size_t i = 0; i < expected.size(); ++i) {
    const json& e = *expected[i].first;
    for (const char* p : kPoints) {
      comparePoints(ck, kBone, field(e, p), field(hrtBones[i], p), 2, kTolBone,
                    [&] { return "bone " + std::to_string(i) + " '" + expected[i].second + "' " + p; });
    }
  }
}

void compareLocator(Checker& ck, const std::string& name, const json& e, const json& a) {
  auto what = [&](const char* f) { return [&, f] { return "locator '" + name + "'" + suffix(f); }; };
  if (e.is_null() || a.is_null()) {
    if (e.is_null() != a.is_null()) ck.fail(what(""), "expected " + e.dump() + ", actual " + a.dump());
    return;
  }
  comparePoints(ck, kLocator, field(e, "position"), field(a, "position"), 3, kTolLocator, what("position"));
  ck.number(kLocator, field(e, "rotationDeg"), field(a, "rotationDeg"), kTolLocator, what("rotationDeg"));
  comparePoints(ck, kLocator, field(e, "scale"), field(a, "scale"), 2, kTolLocator, what("scale"));
}

void compareLocators(Checker& ck, const json& refLoc, const json& hrtLoc, const PropsQuirk& quirk) {
  if (!refLoc.is_object() || !hrtLoc.is_object()) {
    ck.fail([] { return std::string("locators"); }, "expected an object");
    return;
  }
  if (quirk.active) {   // the reference searched both trees: compare what hrt lists
    for (auto entry = hrtLoc.begin(); entry != hrtLoc.end(); ++entry) {
      const std::string& name = entry.key();
      const json& a = entry.value();
      const auto it = refLoc.find(name);
      if (it == refLoc.end()) {
        ck.fail([&] { return "locator '" + name + "'"; }, "not in the reference");
      } else {
        compareLocator(ck, name, *it, a);
      }
    }
    return;
  }
  for (auto entry = refLoc.begin(); entry != refLoc.end(); ++entry) {
    const std::string& name = entry.key();
    const json& e = entry.value();
    const auto it = hrtLoc.find(name);
    if (it == hrtLoc.end()) {
      ck.fail([&] { return "locator '" + name + "'"; }, "missing from hrt's locators");
    } else {
      compareLocator(ck, name, e, *it);
    }
  }
}

class ConformanceClip : public ::testing::TestWithParam<ClipCase> {};

TEST_P(ConformanceClip, MatchesReference) {
  const ClipCase& c = GetParam();
  if (c.exportName.empty() || !dataPresent()) GTEST_SKIP() << skipMessage();
  const std::string label = c.exportName + "/" + c.clipName;

  std::string error;
  const Project* project = loadExport(c.exportName, error);
  ASSERT_NE(project, nullptr) << "loading " << c.exportName << ": " << error;
  const std::optional<json> refDoc = parseFile(c.file, error);
  ASSERT_TRUE(refDoc) << error;
  const json& ref = *refDoc;

  const Index clipIndex = project->findClip(c.clipName);
  ASSERT_NE(clipIndex, kNoIndex) << label << ": hrt has no clip named '" << c.clipName << "'";
  ASSERT_EQ(text(field(ref, "clip")), c.clipName) << label << ": the file's clip name";
  const json& refFrames = field(ref, "frames");
  ASSERT_TRUE(refFrames.is_array() && !refFrames.empty()) << label << ": no frames";

  report::PoseReportOptions options;
  options.exportName = c.exportName;
  const json& refResolution = field(ref, "resolution");
  if (refResolution.is_string()) options.resolution = refResolution.get<std::string>();
  options.meshStep = kMeshStep;
  for (const json& f : refFrames) options.frames.push_back(field(f, "frame").get<double>());
  const Result<std::string> report = report::poseReport(*project, clipIndex, options);
  ASSERT_TRUE(report.ok()) << label << ": " << report.error().toString();
  const json hrt = json::parse(*report, nullptr, false);
  ASSERT_FALSE(hrt.is_discarded()) << label << ": poseReport returned invalid JSON";

  const PropsQuirk quirk = detectPropsQuirk(*project, clipIndex, ref, error);
  ASSERT_TRUE(error.empty()) << label << ": " << error;

  // Null reference draws (a loose-sprite export): the expected draws of conformance-loose, by frame.
  std::map<double, json> looseDraws;
  bool drawsNull = false;
  for (const json& f : refFrames) drawsNull = drawsNull || field(f, "draws").is_null();
  if (drawsNull && fs::is_directory(looseDir())) {
    const fs::path looseFile = looseDir() / c.exportName / (c.clipName + ".json");
    ASSERT_TRUE(fs::is_regular_file(looseFile))
        << label << ": the reference has no draws and " << looseFile << " does not exist";
    std::optional<json> loose = parseFile(looseFile, error);
    ASSERT_TRUE(loose) << error;
    for (const json& f : field(*loose, "frames")) {
      looseDraws[field(f, "frame").get<double>()] = field(f, "draws");
    }
    // Its draws were made at this resolution; where the reference names none, hrt's default must be it.
    const json& looseResolution = field(*loose, "resolution");
    if (looseResolution.is_string()) {
      EXPECT_EQ(looseResolution, field(hrt, "resolution")) << label << ": resolution of conformance-loose";
    }
  }

  Checker ck(label);
  ck.same(field(ref, "kind"), field(hrt, "kind"), [] { return std::string("kind"); });
  if (refResolution.is_string()) ck.same(refResolution, field(hrt, "resolution"), [] { return std::string("resolution"); });
  const double refLength = field(ref, "length").get<double>();
  const double hrtLength = field(hrt, "length").get<double>();
  std::string note;
  if (drawsNull) {
    note = looseDraws.empty() ? "  [no reference draws: ../shared/conformance-loose absent]"
                              : "  [draws from conformance-loose]";
  }
  if (quirk.active) {
    const double own = ownLength(*project, project->clips[clipIndex]);
    note += "  [props quirk: only play '" + quirk.propPlay + "' compared; length " + fmt(hrtLength) + " (own " +
           fmt(own) + "), reference " + fmt(refLength) + "]";
    EXPECT_NEAR(hrtLength, own, kTolLength) << label << ": length must be the max over the clip's own exposures";
    EXPECT_LE(hrtLength, refLength + kTolLength) << label << ": the reference's length includes the prop's";
  } else {
    EXPECT_NEAR(hrtLength, refLength, kTolLength) << label << ": length";
  }

  const json& hrtFrames = field(hrt, "frames");
  ASSERT_TRUE(hrtFrames.is_array() && hrtFrames.size() == refFrames.size())
      << label << ": " << refFrames.size() << " frames expected, " << hrtFrames.size() << " reported";
  for (size_t fi = 0; fi < refFrames.size(); ++fi) {
    const json& e = refFrames[fi];
    const json& a = hrtFrames[fi];
    ck.setFrame(field(e, "frame").get<double>());
    ck.same(field(e, "frame"), field(a, "frame"), [] { return std::string("frame"); });
    const json& refDraws = field(e, "draws");
    if (!refDraws.is_null()) {
      compareDraws(ck, refDraws, field(a, "draws"), quirk, false);
    } else if (!looseDraws.empty()) {
      const auto loose = looseDraws.find(field(e, "frame").get<double>());
      if (loose == looseDraws.end()) {
        ck.fail([] { return std::string("draws"); }, "frame missing from conformance-loose");
      } else {
        compareDraws(ck, loose->second, field(a, "draws"), quirk, true);
      }
    }
    compareNodes(ck, field(e, "nodes"), field(a, "nodes"), quirk);
    compareBones(ck, field(e, "bones"), field(a, "bones"), quirk);
    compareLocators(ck, field(e, "locators"), field(a, "locators"), quirk);
  }
  ck.clearFrame();
  ck.finish();

  printStats(label, ck.stats(), false, note);
  recordProperties(ck.stats());
  registry().clips.emplace_back(label, ck.stats());
}

INSTANTIATE_TEST_SUITE_P(Conformance, ConformanceClip, ::testing::ValuesIn(clipCases()),
                         [](const ::testing::TestParamInfo<ClipCase>& p) {
                           if (p.param.exportName.empty()) return std::string("NoReferenceData");
                           return sanitize(p.param.exportName + "_" + p.param.clipName);
                         });

// ---- curves.json ------------------------------------------------------------------------------

const char* kindName(CurveKind k) {
  switch (k) {
    case CurveKind::Bezier: return "bezier";
    case CurveKind::Linear: return "linear";
    case CurveKind::Catmull: return "catmull";
    case CurveKind::Pivot: return "pivot";
  }
  return "?";
}

class ConformanceCurves : public ::testing::TestWithParam<std::string> {};

TEST_P(ConformanceCurves, MatchReference) {
  const std::string& exportName = GetParam();
  if (exportName.empty() || !dataPresent()) GTEST_SKIP() << skipMessage();
  const std::string label = exportName + "/curves.json";

  std::string error;
  const Project* project = loadExport(exportName, error);
  ASSERT_NE(project, nullptr) << "loading " << exportName << ": " << error;
  const std::optional<json> refDoc = parseFile(conformanceDir() / exportName / "curves.json", error);
  ASSERT_TRUE(refDoc) << error;
  const json& animations = field(*refDoc, "animations");
  ASSERT_TRUE(animations.is_object()) << label << ": no animations";

  std::unordered_map<std::string, Index> animationByName;
  for (Index a = 0; a < project->animations.size(); ++a) {
    animationByName.emplace(std::string(project->str(project->animations[a].name)), a);
  }
  EXPECT_EQ(animations.size(), project->animations.size()) << label << ": number of animations";

  Checker ck(label);
  uint64_t curvesCompared = 0;
  for (auto animEntry = animations.begin(); animEntry != animations.end(); ++animEntry) {
    const std::string& animName = animEntry.key();
    const json& timedValues = animEntry.value();
    const auto found = animationByName.find(animName);
    if (found == animationByName.end()) {
      ck.fail([&] { return "animation '" + animName + "'"; }, "not in hrt's project");
      continue;
    }
    const Animation& anim = project->animations[found->second];
    // Occurrences of each name in file order: "name" is the first, "name#2" the second, ...
    std::unordered_map<std::string_view, std::vector<Index>> byName;
    for (Index i = anim.curves.first; i < anim.curves.end(); ++i) byName[project->str(project->curves[i].name)].push_back(i);
    auto lookup = [&](std::string_view key) -> Index {
      if (auto it = byName.find(key); it != byName.end()) return it->second.front();
      const size_t hash = key.rfind('#');
      if (hash == std::string_view::npos || hash + 1 == key.size()) return kNoIndex;
      size_t n = 0;
      for (char ch : key.substr(hash + 1)) {
        if (ch < '0' || ch > '9') return kNoIndex;
        n = n * 10 + static_cast<size_t>(ch - '0');
      }
      auto it = byName.find(key.substr(0, hash));
      return it != byName.end() && n >= 2 && n <= it->second.size() ? it->second[n - 1] : kNoIndex;
    };

    uint32_t plainKeys = 0;
    for (auto tvEntry = timedValues.begin(); tvEntry != timedValues.end(); ++tvEntry) {
      const std::string& key = tvEntry.key();
      const json& tv = tvEntry.value();
      auto what = [&] { return "animation '" + animName + "' timed value '" + key + "'"; };
      const std::string type = text(field(tv, "type"));
      Index curve = kNoIndex, velocity = kNoIndex;
      const size_t plus = key.find("+velocity:");
      if (plus != std::string::npos) {
        const std::string_view k(key);
        curve = lookup(k.substr(0, plus));
        velocity = lookup(k.substr(plus + 10));
        if (velocity == kNoIndex) {
          ck.fail(what, "velocity curve not found in hrt's animation");
          continue;
        }
        if (type != "catmull+velocity:" + key.substr(plus + 10)) ck.fail(what, "unexpected type '" + type + "'");
      } else {
        ++plainKeys;
        curve = lookup(key);
      }
      if (curve == kNoIndex) {
        ck.fail(what, "not found in hrt's animation");
        continue;
      }
      const CurveKind kind = project->curves[curve].kind;
      const bool is3 = kind == CurveKind::Catmull || kind == CurveKind::Pivot;
      if (type.rfind(kindName(kind), 0) != 0) ck.fail(what, std::string("hrt's curve is a ") + kindName(kind) + ", the reference's a " + type);
      const json& samples = field(tv, "samples");
      if (!samples.is_array()) {
        ck.fail(what, "no samples");
        continue;
      }
      ++curvesCompared;
      const size_t width = is3 ? 4 : 2;
      for (const json& s : samples) {
        if (!s.is_array() || s.size() != width || !s[0].is_number()) {
          ck.fail(what, "sample " + s.dump() + " does not have " + std::to_string(width) + " entries");
          break;
        }
        const double frame = s[0].get<double>();
        auto at = [&](const char* c) { return [&, c] { return what() + " at frame " + fmt(frame) + c; }; };
        if (is3) {
          const Vec3 v = evaluateCurve3(*project, curve, frame, velocity);
          ck.number(kCurve, s[1], json(v.x), kTolCurve, at(" x"), true);
          ck.number(kCurve, s[2], json(v.y), kTolCurve, at(" y"), true);
          ck.number(kCurve, s[3], json(v.z), kTolCurve, at(" z"), true);
        } else {
          ck.number(kCurve, s[1], json(static_cast<double>(evaluateCurve(*project, curve, frame))), kTolCurve, at(""),
                    true);
        }
      }
    }
    // The reference lists every timed value of the animation once (plus the +velocity variants).
    if (plainKeys != anim.curves.count) {
      ck.fail([&] { return "animation '" + animName + "'"; },
              std::to_string(plainKeys) + " timed values in the reference, " + std::to_string(anim.curves.count) +
                  " curves in hrt's animation");
    }
  }
  ck.finish();
  EXPECT_GT(curvesCompared, 0u) << label;

  printStats(label, ck.stats(), true);
  recordProperties(ck.stats());
  registry().curves.emplace_back(label, ck.stats());
}

INSTANTIATE_TEST_SUITE_P(Conformance, ConformanceCurves, ::testing::ValuesIn(curveCases()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           return p.param.empty() ? std::string("NoReferenceData") : sanitize(p.param);
                         });

}  // namespace
}  // namespace hrt
