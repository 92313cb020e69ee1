// docs/case-format.md is generated from the fields() lists; this test keeps the committed file
// in step. To update: TCSIM_UPDATE_DOCS=1 ./build/tests/test_io --gtest_filter=CaseDocs.*
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/case_spec.hpp"
#include "io/docs_writer.hpp"
#include "io/yaml_reader.hpp"

using namespace tcsim::io;

TEST(CaseDocs, CommittedFileIsUpToDate) {
  const std::string committed = std::string(TCSIM_SOURCE_DIR) + "/docs/case-format.md";
  const std::string fresh = case_format_markdown();
  if (std::getenv("TCSIM_UPDATE_DOCS")) std::ofstream(committed, std::ios::binary) << fresh;
  std::ifstream f(committed, std::ios::binary);
  std::stringstream old;
  old << f.rdbuf();
  if (old.str() != fresh) {
    const std::string out = std::string(TCSIM_BINARY_DIR) + "/case-format.md";
    std::ofstream(out, std::ios::binary) << fresh;
    FAIL() << "docs/case-format.md is stale: the regenerated text is in " << out
           << "\n  diff -u " << committed << " " << out
           << "\n  update with: TCSIM_UPDATE_DOCS=1 " << "test_io --gtest_filter=CaseDocs.*";
  }
}

TEST(CaseDocs, UnitsFromKeyNames) {
  EXPECT_EQ(unit_of("p_mw"), "MW");
  EXPECT_EQ(unit_of("q_mvar"), "Mvar");
  EXPECT_EQ(unit_of("s_mva"), "MVA");
  EXPECT_EQ(unit_of("H_s"), "s");
  EXPECT_EQ(unit_of("x_pu_per_km"), "pu/km");
  EXPECT_EQ(unit_of("length_km"), "km");
  EXPECT_EQ(unit_of("circuits"), "");
}

// Absent sub-blocks keep the struct's member initialisers, so those must equal the declared
// defaults: walk every spec struct and compare.
namespace {
struct DefaultsAgree {
  std::string path;
  std::vector<std::string>* bad;
  void num(const char* k, double& x, Num o) {
    if (o.def && *o.def != x) bad->push_back(path + k);
  }
  void integer(const char* k, long& x, Int o) {
    if (o.def && *o.def != x) bad->push_back(path + k);
  }
  void text(const char* k, std::string& x, Text o) {
    if (o.def && *o.def != x) bad->push_back(path + k);
  }
  void flag(const char* k, bool& x, Flag o) {
    if (o.def != x) bad->push_back(path + k);
  }
  void ref(const char*, std::string&, Ref) {}
  void numlist(const char*, std::vector<double>&, Num, const char*) {}
  void textlist(const char*, std::vector<std::string>&, const char*) {}
  void loc(SourceLoc&) {}
  template <class T> void sub(const char* k, T& x, Sub) {
    DefaultsAgree d{path + k + ".", bad};
    x.fields(d);
  }
  template <class T, class O> void optional(const char*, std::optional<T>&, O) {}
  template <class T> void list(const char* k, std::vector<T>&, const char*) {
    T e{};
    DefaultsAgree d{path + k + "[].", bad};
    e.fields(d);
  }
};
}  // namespace

TEST(CaseDocs, MemberInitialisersMatchDeclaredDefaults) {
  std::vector<std::string> bad;
  CaseSpec c;
  DefaultsAgree d{"", &bad};
  c.fields(d);
  EXPECT_TRUE(bad.empty()) << ::testing::PrintToString(bad);
}
