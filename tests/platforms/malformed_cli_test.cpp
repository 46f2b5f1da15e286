// The malformed set through the real command line: every .gltf/.glb under TWINLIGHT_ASSETS/
// malformed (glTF-Validator's test files with their expected reports, tinygltf's and assimp's
// broken files) is rendered at 64x48 with a 10 s limit each. Each must exit 0 (it renders) or exit
// 2 with exactly one line; a file whose validator report lists an error that would make rendering
// read out of bounds or loop must exit 2. Prints the counts by outcome.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "gl_test_support.hpp"

using namespace twinlight;  // core::, modern::, legacy::, platform::, cli::

namespace {

namespace fs = std::filesystem;

// Validator codes (severity 0, errors) that mean an out-of-bounds read or a loop if rendered.
const std::set<std::string> kMustRefuse = {
    "ACCESSOR_TOO_LONG",
    "BUFFER_VIEW_TOO_LONG",
    "ACCESSOR_INDEX_OOB",
    "ACCESSOR_SPARSE_COUNT_OUT_OF_RANGE",
    "NODE_LOOP",
    "BUFFER_BYTE_LENGTH_MISMATCH",
    "BUFFER_MISSING_GLB_DATA",
    "GLB_LENGTH_MISMATCH",
    "GLB_LENGTH_TOO_SMALL",
    "GLB_CHUNK_TOO_BIG",
    "GLB_CHUNK_LENGTH_UNALIGNED",
    "GLB_UNEXPECTED_END_OF_CHUNK_DATA",
    "GLB_UNEXPECTED_END_OF_CHUNK_HEADER",
    "GLB_UNEXPECTED_END_OF_HEADER",
};

// The must-refuse codes the file's report lists, "" when it has none (or no report).
std::string must_refuse_codes(const fs::path& file) {
  std::ifstream in(file.string() + ".report.json");
  if (!in) return "";
  nlohmann::json r = nlohmann::json::parse(in, nullptr, false);
  std::string codes;
  if (r.is_discarded()) return codes;
  for (const auto& m : r["issues"]["messages"]) {
    if (m.value("severity", -1) != 0) continue;
    const std::string code = m.value("code", "");
    if (kMustRefuse.count(code) && codes.find(code) == std::string::npos) {
      codes += (codes.empty() ? "" : ",") + code;
    }
  }
  return codes;
}

struct Outcome {
  fs::path file;
  int code = -1;
  std::string output;
  std::string must_refuse;
};

TEST(MalformedCli, every_file_renders_or_fails_with_one_line_and_oob_or_loop_files_exit_2) {
  std::vector<Outcome> runs;
  for (const auto& e : fs::recursive_directory_iterator(TWINLIGHT_ASSETS "/malformed")) {
    const std::string ext = e.path().extension().string();
    if (ext == ".gltf" || ext == ".glb") runs.push_back({e.path(), -1, "", ""});
  }
  std::sort(runs.begin(), runs.end(), [](auto& a, auto& b) { return a.file < b.file; });
  ASSERT_GT(runs.size(), 100u);
  const fs::path out_dir = fs::path(TWINLIGHT_OUT) / "malformed_cli";
  fs::create_directories(out_dir);
  std::atomic<size_t> next{0};
  auto worker = [&](int id) {
    const std::string png = (out_dir / ("out" + std::to_string(id) + ".png")).string();
    for (size_t i = next++; i < runs.size(); i = next++) {
      Outcome& o = runs[i];
      o.must_refuse = must_refuse_codes(o.file);
      o.code =
          testing_gl::run_cli("render --scene '" + o.file.string() + "' --size 64x48 --out " + png,
                              &o.output, "timeout 10");
    }
  };
  std::thread a(worker, 0), b(worker, 1);
  a.join();
  b.join();
  std::map<std::string, int> counts;
  for (const Outcome& o : runs) {
    const int lines = static_cast<int>(std::count(o.output.begin(), o.output.end(), '\n'));
    if (o.code == 0) {
      ++counts["exit 0 (rendered)"];
    } else if (o.code == 2) {
      ++counts[o.must_refuse.empty() ? "exit 2 (refused)" : "exit 2 (refused, out-of-bounds/loop)"];
      EXPECT_EQ(lines, 1) << o.file << ":\n" << o.output;
    } else {
      ++counts["other exit " + std::to_string(o.code)];
      ADD_FAILURE() << o.file << ": exit " << o.code << " (124 = timeout)\n" << o.output;
    }
    EXPECT_TRUE(o.must_refuse.empty() || o.code == 2)
        << o.file << " lists " << o.must_refuse << " but exited " << o.code << "\n"
        << o.output;
  }
  std::printf("  malformed set, %zu files:\n", runs.size());
  for (const auto& [what, n] : counts) std::printf("    %-40s %d\n", what.c_str(), n);
}

}  // namespace
