// The resolved-case writer without yaml-cpp's emitter (io/yaml_text_writer.hpp) writes the text
// yaml-cpp's emitter wrote through io::Writer, byte for byte, for every case that loads.
#include <gtest/gtest.h>
#include <yaml-cpp/emitter.h>

#include <filesystem>
#include <random>

#include "io/case_loader.hpp"
#include "io/yaml_text_writer.hpp"
#include "io/yaml_writer.hpp"

using namespace tcsim::io;

namespace {

std::string via_emitter(CaseSpec spec) {
  YAML::Emitter out;
  Writer w(out);
  w.write_struct(spec);
  return out.c_str();
}

std::string via_text(CaseSpec spec) {
  std::string out;
  TextWriter(out).write_struct(spec);
  return out;
}

}  // namespace

TEST(YamlTextWriter, WritesTheEmittersTextForEveryShippedCase) {
  namespace fs = std::filesystem;
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(TCSIM_SOURCE_DIR) + "/cases")) {
    if (e.path().extension() != ".yaml") continue;
    CaseSpec spec;
    try {
      spec = load_case(e.path().string());
    } catch (const InputError&) {
      continue;  // batch and tune specs live next to the cases
    }
    EXPECT_EQ(via_text(spec), via_emitter(spec)) << e.path();
    // The header and the final newline are the loader's.
    EXPECT_EQ(spec.resolved_yaml.substr(spec.resolved_yaml.find("\nname:") + 1),
              via_emitter(spec) + "\n")
        << e.path();
    ++compared;
  }
  EXPECT_GE(compared, 25);
}

TEST(YamlTextWriter, EmptyListsAndMapsAndEscapedTextsAsTheEmitter) {
  CaseSpec spec = load_case_text(
      "name: \"quote \\\" back \\\\ tab \\t nl \\n é\"\n"
      "description: \"- not a list: # nor a comment\"\n"
      "buses: [{id: A}, {id: B}]\n"
      "lines: [{id: L1, from: A, to: B, x_pu: 0.1}]\n"
      "generators: [{id: G1, bus: A, slack: true}]\n",
      "in.yaml");
  EXPECT_EQ(via_text(spec), via_emitter(spec));
}

TEST(YamlTextWriter, QuotedTextsAsTheEmitterOnRandomBytes) {
  std::mt19937 rng(11);
  for (int k = 0; k < 3000; ++k) {
    std::string s(rng() % 12, ' ');
    // Mostly printable ASCII, some control bytes and bytes >= 0x80 (valid UTF-8 or not).
    for (char& c : s) c = static_cast<char>(rng() % 8 ? 0x20 + rng() % 95 : rng() % 256);
    std::string ours;
    TextWriter::append_quoted(ours, s);
    YAML::Emitter e;
    e << YAML::DoubleQuoted << s;
    EXPECT_EQ(ours, std::string(e.c_str())) << s;
  }
}
