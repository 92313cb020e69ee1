// An in-memory import (`extends: [FILE.raw, FILE.dyr]`) takes the tree built with the case text
// instead of parsing that text back (io::imported_case): the tree must be exactly the parse, node
// for node (kind, text, quoting, file, line, column), so every error message that points into an
// imported case reads as before. Checked on the four PSS/E systems with their DYR files, the RAW
// quirks file and the MATPOWER files.
#include <gtest/gtest.h>

#include <string>

#include "io/case_loader.hpp"
#include "io/matpower.hpp"
#include "io/psse_dyr.hpp"
#include "io/psse_raw.hpp"

namespace tcsim::io {
namespace {

const std::string kSrc = std::string(TCSIM_SOURCE_DIR) + "/";

// Empty when equal, else the first difference with its path.
std::string difference(const YNode& a, const YNode& b, const std::string& path) {
  auto at = [&](const std::string& what) {
    return path + " (" + std::to_string(b.line) + ":" + std::to_string(b.col) + "): " + what;
  };
  if (a.kind != b.kind) return at(std::string("kind ") + a.kind_name() + " vs " + b.kind_name());
  if (a.scalar != b.scalar) return at("text '" + a.scalar + "' vs '" + b.scalar + "'");
  if (a.quoted != b.quoted) return at("quoting");
  if (a.line != b.line || a.col != b.col)
    return at("at " + std::to_string(a.line) + ":" + std::to_string(a.col));
  if (!a.file || !b.file || *a.file != *b.file) return at("file");
  if (a.map.size() != b.map.size() || a.seq.size() != b.seq.size()) return at("size");
  for (std::size_t i = 0; i < a.map.size(); ++i) {
    const std::string p = path + "." + b.map[i].first.scalar;
    if (auto d = difference(a.map[i].first, b.map[i].first, p + " (key)"); !d.empty()) return d;
    if (auto d = difference(a.map[i].second, b.map[i].second, p); !d.empty()) return d;
  }
  for (std::size_t i = 0; i < a.seq.size(); ++i)
    if (auto d = difference(a.seq[i], b.seq[i], path + "[" + std::to_string(i) + "]"); !d.empty())
      return d;
  return "";
}

void expect_tree_is_the_parse(const ImportedNetwork& net, const std::string& label) {
  const std::string file = label + " (imported)";
  const ImportedCase c = imported_case(net, file);
  EXPECT_EQ(c.text, write_case_yaml(net));
  ASSERT_FALSE(c.tree.is_null()) << label;
  Diagnostics diag;
  const YNode parsed = parse_yaml(c.text, file, diag);
  ASSERT_TRUE(diag.empty()) << label;
  EXPECT_EQ(difference(c.tree, parsed, "(document)"), "") << label;
  // The comparison sees a column off by one deep in the tree.
  YNode moved = c.tree;
  ++moved.map.back().second.seq.back().map.back().second.col;
  EXPECT_NE(difference(moved, parsed, "(document)"), "") << label;
}

TEST(ImportedCase, TreeIsTheParseOfItsTextForThePsseSystems) {
  const char* systems[][2] = {{"kundur", "kundur_full"},
                              {"ieee14", "ieee14"},
                              {"npcc", "npcc_full"},
                              {"wecc", "wecc_full"}};
  for (const auto& s : systems) {
    const std::string raw = kSrc + "cases/psse/" + s[0] + ".raw";
    expect_tree_is_the_parse(read_psse_raw(raw), raw);  // flow mappings only
    expect_tree_is_the_parse(import_psse(raw, {kSrc + "cases/psse/" + s[1] + ".dyr"}), raw);
  }
}

TEST(ImportedCase, TreeIsTheParseOfItsTextForTheImportQuirks) {
  const std::string raw = kSrc + "tests/io/data/psse/quirks.raw";
  expect_tree_is_the_parse(read_psse_raw(raw), raw);
  for (const char* m : {"case9.m", "quirks.m"}) {
    const std::string path = kSrc + "tests/io/data/matpower/" + m;
    expect_tree_is_the_parse(read_matpower(path, {.f_hz = 60}), path);
  }
}

std::vector<std::string> errors_of(const std::string& path,
                                   const std::vector<std::string>& overrides) {
  try {
    load_case(path, overrides);
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

// Errors in an imported element point into the text `tcsim import` writes (the messages as they
// were when that text was parsed back).
TEST(ImportedCase, ErrorsPointIntoTheImportedText) {
  const std::string c = kSrc + "cases/psse/kundur_fault.yaml",
                    raw = kSrc + "cases/psse/kundur.raw (imported)";
  EXPECT_EQ(errors_of(c, {"lines.5_6_2.r_pu=0", "lines.5_6_2.x_pu=0"}),
            std::vector<std::string>{raw + ":31:5: lines[5_6_2].x_pu: zero series impedance"});
  const auto refs = errors_of(c, {"buses=[{id: \"1\"}]"});
  ASSERT_GE(refs.size(), 2u);
  EXPECT_EQ(refs[0], raw + ":30:25: lines[5_6_1].from: no bus '5' (did you mean '1'?)");
  EXPECT_EQ(refs[1], raw + ":30:34: lines[5_6_1].to: no bus '6' (did you mean '1'?)");
}

// What the tree cannot reproduce falls back to the text: a line break in a source comment.
TEST(ImportedCase, TextsTheTreeWouldNotReproduceLeaveItNull) {
  ImportedNetwork net = read_psse_raw(kSrc + "cases/psse/kundur.raw");
  ImportedNetwork odd = net;
  odd.bus_src[0] += "\nbuses: oops";
  EXPECT_TRUE(imported_case(odd, "x").tree.is_null());
  odd = net;
  odd.spec.description = "tab\there";
  EXPECT_TRUE(imported_case(odd, "x").tree.is_null());
  EXPECT_FALSE(imported_case(net, "x").tree.is_null());
}

}  // namespace
}  // namespace tcsim::io
