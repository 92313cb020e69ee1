// The repository stands on its own: no file in it may point at the notes-and-data folder that
// sits beside our checkouts (a sibling directory, reached as "..", or by its absolute path under
// /work). Design notes live in docs/design.md, the sources of the case data in
// docs/data-sources.md, and numbers a test compares against live in the test or in
// tests/<layer>/data.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Built from pieces so that this file does not contain the strings it looks for.
std::vector<std::string> needles() {
  const std::string folder = std::string("sha") + "red";
  return {std::string("..") + "/" + folder, std::string("/wo") + "rk/" + folder};
}

// Returns the first needle found in the file, or an empty string.
std::string find_needle(const fs::path& file, const std::vector<std::string>& needles) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  for (const auto& n : needles)
    if (text.find(n) != std::string::npos) return n;
  return {};
}

}  // namespace

TEST(SelfContained, NoFileRefersToTheSharedFolderBesideTheCheckout) {
  const fs::path root = TCSIM_SOURCE_DIR;
  const std::vector<std::string> files = {"README.md", "CMakeLists.txt"};
  const std::vector<std::string> dirs = {"docs", "src", "tests", "cases", "tools", "bench",
                                         "cmake", ".ci"};
  const auto n = needles();
  std::vector<fs::path> to_scan;
  for (const auto& f : files)
    if (fs::is_regular_file(root / f)) to_scan.push_back(root / f);
  for (const auto& d : dirs) {
    if (!fs::is_directory(root / d)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / d))
      if (e.is_regular_file()) to_scan.push_back(e.path());
  }
  ASSERT_TRUE(std::any_of(to_scan.begin(), to_scan.end(),
                          [&](const fs::path& p) { return p == root / "README.md"; }))
      << "README.md not found under " << root;

  std::vector<std::string> offenders;
  for (const auto& p : to_scan)
    if (const std::string hit = find_needle(p, n); !hit.empty())
      offenders.push_back(fs::relative(p, root).generic_string() + " (contains \"" + hit + "\")");
  std::sort(offenders.begin(), offenders.end());
  std::string list;
  for (const auto& o : offenders) list += "\n  " + o;
  EXPECT_TRUE(offenders.empty())
      << offenders.size() << " file(s) point outside the repository; point them at docs/design.md, "
      << "docs/data-sources.md, docs/tcsc.md or the primary source instead, and copy any numbers a "
      << "test needs into the repository (tests/<layer>/data or the test itself):" << list;
}

// The scan itself works: a file holding a needle is found, one without is not.
TEST(SelfContained, ScannerFindsANeedle) {
  const fs::path dir = fs::path(TCSIM_BINARY_DIR) / "self_contained_probe";
  fs::create_directories(dir);
  const auto n = needles();
  const fs::path bad = dir / "bad.md", good = dir / "good.md";
  std::ofstream(bad, std::ios::binary) << "see " << n[0] << "/DESIGN.md\n";
  std::ofstream(good, std::ios::binary) << "see docs/design.md\n";
  EXPECT_EQ(find_needle(bad, n), n[0]);
  EXPECT_EQ(find_needle(good, n), "");
  fs::remove_all(dir);
}
