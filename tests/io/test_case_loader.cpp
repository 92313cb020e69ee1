// Case loader: extends merging, overrides, and the exact shape of every kind of input error.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "io/case_loader.hpp"

using namespace tcsim::io;

namespace {

const std::string kData = std::string(TCSIM_SOURCE_DIR) + "/tests/io/data/";

// A minimal valid case; tests append or substitute lines.
const std::string kMini = R"(buses:
  - {id: A}
  - {id: B}
lines:
  - {id: L1, from: A, to: B, x_pu: 0.1}
generators:
  - {id: G1, bus: A, slack: true}
)";

std::vector<std::string> errors_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_case_text(text, "in.yaml", overrides);
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

std::vector<std::string> file_errors(const std::string& file, const std::vector<std::string>& overrides = {}) {
  try {
    load_case(kData + file, overrides);
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

// One error exactly equal to `expected`.
#define EXPECT_ONE_ERROR(errs, expected)                  \
  do {                                                    \
    auto e_ = (errs);                                     \
    ASSERT_EQ(e_.size(), 1u) << ::testing::PrintToString(e_); \
    EXPECT_EQ(e_[0], expected);                           \
  } while (0)

}  // namespace

TEST(CaseLoader, ReadsValidCaseWithDefaults) {
  CaseSpec c = load_case(kData + "base.yaml");
  EXPECT_EQ(c.name, "base");
  ASSERT_EQ(c.buses.size(), 3u);
  EXPECT_EQ(c.buses[0].id, "1");
  EXPECT_DOUBLE_EQ(c.buses[0].v_kv, 20);
  EXPECT_DOUBLE_EQ(c.buses[1].v_pu, 1.0);  // default
  ASSERT_EQ(c.lines.size(), 1u);
  ASSERT_TRUE(c.lines[0].length_km);
  EXPECT_DOUBLE_EQ(c.lines[0].x_total(), 0.1);
  EXPECT_DOUBLE_EQ(c.transformers[0].s_mva, 900);
  EXPECT_DOUBLE_EQ(c.loads[0].p_model.p, 1.0);
  EXPECT_DOUBLE_EQ(c.simulation.t_end, 5);
  EXPECT_EQ(c.simulation.formulation, "phasor");
  EXPECT_EQ(c.generators[1].where.file, kData + "base.yaml");
  EXPECT_EQ(c.generators[1].where.line, 19);
  EXPECT_EQ(c.generators[1].where.path, "generators[G2]");
  EXPECT_EQ(c.source_file, kData + "base.yaml");
}

TEST(CaseLoader, ExtendsMergesMapsByKeyAndListsById) {
  CaseSpec c = load_case(kData + "variant.yaml");
  EXPECT_EQ(c.name, "variant");
  ASSERT_EQ(c.generators.size(), 3u);
  EXPECT_EQ(c.generators[1].id, "G2");
  EXPECT_DOUBLE_EQ(c.generators[1].p_mw, 150);  // overlay wins
  EXPECT_EQ(c.generators[1].bus, "3");          // kept from the base
  EXPECT_EQ(c.generators[2].id, "G3");          // appended
  EXPECT_EQ(c.record.signals, std::vector<std::string>{"bus.3.v_pu"});  // replaced
  EXPECT_DOUBLE_EQ(c.simulation.t_end, 5);      // untouched sub-map survives
  // Locations follow the values: G2 was defined in base.yaml, G3 in variant.yaml.
  EXPECT_EQ(c.generators[1].where.file, kData + "base.yaml");
  EXPECT_EQ(c.generators[2].where.file, kData + "variant.yaml");
}

TEST(CaseLoader, ExtendsListRelativeToIncludingFile) {
  CaseSpec c = load_case(kData + "sub/child.yaml");
  EXPECT_EQ(c.simulation.formulation, "emt");
  ASSERT_EQ(c.loads.size(), 2u);
  EXPECT_EQ(c.loads[1].id, "D2");
}

TEST(CaseLoader, ExtendsCycleIsAnError) {
  auto e = file_errors("cycle_a.yaml");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], kData + "cycle_b.yaml:1:10: extends: extends cycle: " + kData + "cycle_a.yaml -> " + kData +
                      "cycle_b.yaml -> " + kData + "cycle_a.yaml");
}

TEST(CaseLoader, ExtendsSelfIsACycle) {
  EXPECT_ONE_ERROR(errors_of("extends: in.yaml\n"), "in.yaml:1:10: extends: extends cycle: in.yaml -> in.yaml");
}

TEST(CaseLoader, MissingBaseNamesTheExtendsLine) {
  EXPECT_ONE_ERROR(file_errors("missing_base.yaml"),
                   kData + "missing_base.yaml:2:10: extends: cannot open '" + kData +
                       "does_not_exist.yaml': no such file");
}

TEST(CaseLoader, MissingTopLevelFile) {
  EXPECT_ONE_ERROR(file_errors("nope.yaml"), kData + "nope.yaml:1:1: (document): cannot open '" + kData +
                                                 "nope.yaml': no such file");
}

TEST(CaseLoader, ErrorAfterMergeNamesTheFileTheValueCameFrom) {
  EXPECT_ONE_ERROR(file_errors("typo_child.yaml"),
                   kData + "typo_base.yaml:3:14: generators[G2].p_mv: unknown key 'p_mv' (did you mean 'p_mw'?)");
}

TEST(CaseLoader, DocumentLevelErrors) {
  EXPECT_ONE_ERROR(file_errors("empty.yaml"), kData + "empty.yaml:1:1: (document): the document is empty");
  EXPECT_ONE_ERROR(file_errors("list.yaml"),
                   kData + "list.yaml:1:1: (document): expected a mapping at the top level, got a list");
  EXPECT_ONE_ERROR(file_errors("two_docs.yaml"),
                   kData + "two_docs.yaml:2:1: (document): more than one YAML document in the file");
  auto e = file_errors("syntax.yaml");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind(kData + "syntax.yaml:", 0), 0u) << e[0];
  EXPECT_NE(e[0].find("(document): YAML syntax: "), std::string::npos) << e[0];
  EXPECT_ONE_ERROR(errors_of("a: 1\na: 2\n"), "in.yaml:2:1: (document): duplicate key 'a'");
  EXPECT_ONE_ERROR(errors_of("? [a]\n: 1\n"), "in.yaml:1:3: (document): a mapping key must be a scalar, not a sequence");
}

TEST(CaseLoader, UnknownKeysWithAndWithoutHint) {
  EXPECT_ONE_ERROR(errors_of(kMini + "simulaton: {t_end: 3}\n"),
                   "in.yaml:8:1: simulaton: unknown key 'simulaton' (did you mean 'simulation'?)");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {T_END: 3}\n"),
                   "in.yaml:8:14: simulation.T_END: unknown key 'T_END' (did you mean 't_end'?)");
  auto e = errors_of(kMini + "record: {zzzzzz: 1}\n");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "in.yaml:8:10: record.zzzzzz: unknown key 'zzzzzz'; expected one of: dt, signals");
}

TEST(CaseLoader, TypeErrors) {
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {t_end: abc}\n"),
                   "in.yaml:8:21: simulation.t_end: expected a number, got 'abc'");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {t_end: \"3\"}\n"),
                   "in.yaml:8:21: simulation.t_end: expected a number, got the quoted text \"3\"");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {seed: 1.5}\n"),
                   "in.yaml:8:20: simulation.seed: expected an integer, got '1.5'");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: [1]\n"),
                   "in.yaml:8:13: simulation: expected a mapping, got a list");
  EXPECT_ONE_ERROR(errors_of(kMini + "shunts: {A: 1}\n"), "in.yaml:8:9: shunts: expected a list, got a mapping");
  EXPECT_ONE_ERROR(errors_of(kMini + "record: {signals: x}\n"),
                   "in.yaml:8:19: record.signals: expected a list of text, got 'x'");
  EXPECT_ONE_ERROR(errors_of(kMini + "name: {a: 1}\n"), "in.yaml:8:7: name: expected text, got a mapping");
  auto bad_flag = kMini;
  bad_flag.replace(bad_flag.find("slack: true"), 11, "slack: yes");
  EXPECT_ONE_ERROR(errors_of(bad_flag), "in.yaml:7:29: generators[G1].slack: expected true or false, got 'yes'");
  EXPECT_EQ(errors_of(kMini + "shunts: [5]\n").at(0), "in.yaml:8:10: shunts[#0]: expected a mapping, got '5'");
}

TEST(CaseLoader, NumbersMustBeFiniteAndInRange) {
  for (const char* v : {".inf", "-.inf", ".nan", "inf", "nan"})
    EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {t_end: " + v + "}\n"),
                     std::string("in.yaml:8:21: simulation.t_end: must be a finite number, got '") + v + "'");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {t_end: 1e999}\n"),
                   "in.yaml:8:21: simulation.t_end: number out of range, got '1e999'");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {t_end: 0}\n"),
                   "in.yaml:8:21: simulation.t_end: must be in (0, 1e+06], got 0");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {max_step: -1}\n"),
                   "in.yaml:8:24: simulation.max_step: must be >= 0, got -1");
  EXPECT_ONE_ERROR(errors_of("buses:\n  - {id: A, v_pu: 2}\n"),
                   "in.yaml:2:19: buses[A].v_pu: must be in [0.5, 1.5], got 2");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {seed: -3}\n"),
                   "in.yaml:8:20: simulation.seed: must be >= 0, got -3");
  EXPECT_TRUE(errors_of(kMini + "simulation: {t_end: +2.5e1}\n").empty());
}

TEST(CaseLoader, MissingRequiredAndBadChoice) {
  EXPECT_ONE_ERROR(errors_of(kMini + "loads:\n  - {id: D1, bus: B}\n"), "in.yaml:9:5: loads[D1].p_mw: required key missing");
  EXPECT_ONE_ERROR(errors_of(kMini + "loads:\n  - {bus: B, p_mw: 1}\n"), "in.yaml:9:5: loads[#0].id: required key missing");
  EXPECT_ONE_ERROR(errors_of(kMini + "simulation: {formulation: emtt}\n"),
                   "in.yaml:8:27: simulation.formulation: must be one of phasor, emt, got 'emtt' (did you mean 'emt'?)");
}

TEST(CaseLoader, DuplicateIds) {
  EXPECT_ONE_ERROR(errors_of(kMini + "loads:\n  - {id: D, bus: B, p_mw: 1}\n  - {id: D, bus: A, p_mw: 2}\n"),
                   "in.yaml:10:10: loads[D].id: duplicate id 'D' (first defined at in.yaml:9:10 in loads)");
  // Lines and transformers share one id space.
  EXPECT_ONE_ERROR(errors_of(kMini + "transformers:\n  - {id: L1, from: A, to: B, x_pu: 0.1}\n"),
                   "in.yaml:9:10: transformers[L1].id: duplicate branch id 'L1' (first defined at in.yaml:5:10 in lines)");
}

TEST(CaseLoader, References) {
  EXPECT_ONE_ERROR(errors_of(kMini + "loads:\n  - {id: D, bus: b, p_mw: 1}\n"),
                   "in.yaml:9:18: loads[D].bus: no bus 'b' (did you mean 'B'?)");
  EXPECT_ONE_ERROR(errors_of(kMini + "loads:\n  - {id: D, bus: Zed, p_mw: 1}\n"), "in.yaml:9:18: loads[D].bus: no bus 'Zed'");
}

TEST(CaseLoader, CaseLevelChecks) {
  auto no_slack = kMini;
  no_slack.replace(no_slack.find(", slack: true"), 13, "");
  EXPECT_ONE_ERROR(errors_of(no_slack), "in.yaml:7:5: generators: no slack generator: mark exactly one with `slack: true`");
  EXPECT_ONE_ERROR(errors_of(kMini + "  - {id: G2, bus: B, slack: true}\n"),
                   "in.yaml:8:5: generators[G2].slack: more than one slack generator ('G1' is already the slack)");
  EXPECT_ONE_ERROR(errors_of(kMini + "  - {id: G2, bus: B}\ntransformers:\n  - {id: T, from: B, to: B, x_pu: 0.1}\n"),
                   "in.yaml:10:5: transformers[T].to: transformer connects bus 'B' to itself");
  EXPECT_EQ(errors_of("buses: [{id: A}, {id: B}]\nlines:\n  - {id: L1, from: A, to: B}\n").at(0),
                   "in.yaml:3:5: lines[L1].x_pu: zero series impedance");
  EXPECT_EQ(errors_of("buses: [{id: A}, {id: B}]\nlines:\n  - {id: L1, from: A, to: B, x_pu_per_km: 1}\n").at(0),
            "in.yaml:3:5: lines[L1].length_km: the *_per_km values need length_km");
}

TEST(CaseLoader, CollectsSeveralErrors) {
  auto e = errors_of(kMini + "simulation: {t_end: -1, rtol: x, formulation: rms}\n");
  ASSERT_EQ(e.size(), 3u);
  EXPECT_NE(e[0].find("simulation.t_end"), std::string::npos);
  EXPECT_NE(e[1].find("simulation.formulation"), std::string::npos);
  EXPECT_NE(e[2].find("simulation.rtol"), std::string::npos);
}

TEST(CaseLoader, Overrides) {
  CaseSpec c = load_case(kData + "variant.yaml",
                         {"generators.G1.p_mw=650", "generators[G3].v_pu=1.01", "simulation.t_end=20",
                          "record.signals=[gen.*.delta_deg, bus.7.v_pu]", "simulation.formulation=emt",
                          "name=  spaced ", "simulation.max_step="});
  EXPECT_DOUBLE_EQ(c.generators[0].p_mw, 650);
  EXPECT_DOUBLE_EQ(c.generators[2].v_pu, 1.01);
  EXPECT_DOUBLE_EQ(c.simulation.t_end, 20);
  EXPECT_EQ(c.record.signals, (std::vector<std::string>{"gen.*.delta_deg", "bus.7.v_pu"}));
  EXPECT_EQ(c.simulation.formulation, "emt");
  EXPECT_EQ(c.name, "spaced");
  EXPECT_DOUBLE_EQ(c.simulation.max_step, 0.0);
  // Creates missing maps.
  CaseSpec d = load_case_text(kMini, "in.yaml", {"simulation.t_end=3", "base.f_hz=50"});
  EXPECT_DOUBLE_EQ(d.simulation.t_end, 3);
  EXPECT_DOUBLE_EQ(d.base.f_hz, 50);
}

TEST(CaseLoader, OverrideErrors) {
  EXPECT_ONE_ERROR(errors_of(kMini, {"simulation.t_end=20", "generators.G9.p_mw=1"}),
                   "--set:2:12: generators: no element with id 'G9' in generators (did you mean 'G1'?)");
  EXPECT_ONE_ERROR(errors_of(kMini, {"simulation.t_end=abc"}), "--set:1:18: simulation.t_end: expected a number, got 'abc'");
  EXPECT_ONE_ERROR(errors_of(kMini, {"simulation.tend=3"}),
                   "--set:1:12: simulation.tend: unknown key 'tend' (did you mean 't_end'?)");
  EXPECT_ONE_ERROR(errors_of(kMini, {"simulation"}), "--set:1:1: (override): expected path.to.key=value, got 'simulation'");
  EXPECT_ONE_ERROR(errors_of(kMini, {"a..b=1"}), "--set:1:3: (override): empty path segment in 'a..b'");
  EXPECT_ONE_ERROR(errors_of(kMini, {"generators.G1.bus.x=1"}), "--set:1:19: generators[G1].bus: is 'A', it has no key 'x'");
  EXPECT_ONE_ERROR(errors_of(kMini, {"name=[unclosed"}), "--set:1:6: name: value is not valid YAML: '[unclosed'");
}

TEST(CaseLoader, ResolvedYamlRoundTrips) {
  CaseSpec c = load_case(kData + "variant.yaml", {"generators.G1.p_mw=650.25"});
  EXPECT_NE(c.resolved_yaml.find("# --set generators.G1.p_mw=650.25"), std::string::npos);
  CaseSpec again = load_case_text(c.resolved_yaml, "resolved.yaml");
  EXPECT_DOUBLE_EQ(again.generators[0].p_mw, 650.25);
  EXPECT_DOUBLE_EQ(again.lines[0].x_total(), c.lines[0].x_total());
  EXPECT_EQ(again.generators.size(), 3u);
  // Idempotent apart from the header comment.
  auto body = [](const std::string& s) { return s.substr(s.find('\n', s.find("\n# --set") + 1)); };
  CaseSpec third = load_case_text(again.resolved_yaml, "resolved.yaml");
  EXPECT_EQ(third.resolved_yaml.substr(third.resolved_yaml.find('\n')), again.resolved_yaml.substr(again.resolved_yaml.find('\n')));
  (void)body;
}

TEST(CaseLoader, DeepNestingIsRejected) {
  std::string deep = "name: " + std::string(100, '[') + std::string(100, ']') + "\n";
  auto e = errors_of(deep);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0], "in.yaml:1:70: (document): nesting deeper than 64 levels");
  // Very deep input (beyond yaml-cpp's own recursion guard) must not overflow the stack either.
  std::string very = std::string(20000, '[');
  EXPECT_EQ(errors_of(very).size(), 1u);
  std::string block;
  for (int i = 0; i < 200; ++i) block += std::string(i, ' ') + "k:\n";
  EXPECT_NE(errors_of(block).at(0).find("nesting deeper than 64 levels"), std::string::npos);
  // Alias expansion obeys the same limits (billion laughs).
  std::string laughs = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 0; i < 9; ++i)
    laughs += std::string(1, char('b' + i)) + ": &" + char('b' + i) + " [*" + char('a' + i) + ", *" + char('a' + i) +
              ", *" + char('a' + i) + ", *" + char('a' + i) + ", *" + char('a' + i) + ", *" + char('a' + i) +
              ", *" + char('a' + i) + ", *" + char('a' + i) + ", *" + char('a' + i) + ", *" + char('a' + i) + "]\n";
  auto le = errors_of(laughs);
  ASSERT_EQ(le.size(), 1u);
  EXPECT_NE(le[0].find("document has more than"), std::string::npos) << le[0];
}

TEST(CaseLoader, HugeFileIsRejected) {
  const std::string path = std::string(TCSIM_BINARY_DIR) + "/huge_case.yaml";
  {
    std::ofstream f(path, std::ios::binary);
    std::string line = "# " + std::string(1022, 'x') + "\n";
    for (int i = 0; i < 8 * 1024 + 1; ++i) f << line;
  }
  try {
    load_case(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0], path + ":1:1: (document): file is larger than 8 MiB");
  }
  std::filesystem::remove(path);
  EXPECT_NE(file_errors("../../../../../../../../../../dev/null").at(0).find("is not a regular file"), std::string::npos);
}

// Random bytes and random mutations of valid cases: the loader must either load or throw
// InputError, never crash or throw anything else. (The libFuzzer target goes much further.)
TEST(CaseLoader, RandomInputsNeverCrash) {
  std::mt19937 rng(12345);
  std::ifstream f(kData + "variant.yaml");
  const std::string seed((std::istreambuf_iterator<char>(f)), {});
  const std::string base = kMini + "loads:\n  - {id: D, bus: B, p_mw: 1, p_model: {z: 0.5}}\nrecord: {signals: [a]}\n";
  const std::string alphabet = "{}[]:,-&*!|>'\"#%@` \n\t.0123456789eE+abcdefghijklmnopqrstuvwxyz_";
  for (int iter = 0; iter < 3000; ++iter) {
    std::string s = iter % 3 == 0 ? seed : base;
    int edits = 1 + int(rng() % 8);
    for (int k = 0; k < edits && !s.empty(); ++k) {
      std::size_t pos = rng() % s.size();
      switch (rng() % 4) {
        case 0: s[pos] = alphabet[rng() % alphabet.size()]; break;
        case 1: s.insert(pos, 1, alphabet[rng() % alphabet.size()]); break;
        case 2: s.erase(pos, 1 + rng() % 4); break;
        case 3: s[pos] = char(rng() % 256); break;
      }
    }
    try {
      load_case_text(s, "fuzz.yaml");
    } catch (const InputError&) {
    }
  }
}

// The fragment of a set of overrides, merged by `extends:` over the document they were meant
// for, gives the same case as the overrides themselves (lists by id, maps by key, new keys).
TEST(CaseLoader, OverridesFragmentExtendsToTheSameCase) {
  namespace fs = std::filesystem;
  const std::vector<std::string> overrides = {"lines.L1.x_pu=0.2", "simulation.t_end=5",
                                              "generators[G1].p_mw=7", "record.signals=[bus.A.v_pu]"};
  Diagnostics diag;
  const YNode doc = parse_yaml(kMini, "mini.yaml", diag);
  const YNode frag = overrides_fragment(doc, overrides, diag);
  ASSERT_TRUE(diag.empty());
  const std::string text = emit_yaml(frag);
  EXPECT_NE(text.find("- id: L1"), std::string::npos) << text;  // a list element, not a key
  const fs::path dir = fs::temp_directory_path() / "tcsim_overrides_fragment";
  fs::create_directories(dir);
  std::ofstream(dir / "base.yaml") << kMini;
  std::ofstream(dir / "frag.yaml") << text;
  std::ofstream(dir / "case.yaml") << "extends: [base.yaml, frag.yaml]\n";
  auto body = [](const std::string& resolved) {  // without the header comments
    return resolved.substr(resolved.find("\n", resolved.rfind("# ")) + 1);
  };
  const CaseSpec via_fragment = load_case((dir / "case.yaml").string());
  const CaseSpec via_overrides = load_case_text(kMini, "in.yaml", overrides);
  EXPECT_DOUBLE_EQ(via_fragment.generators[0].p_mw, 7);
  EXPECT_EQ(body(via_fragment.resolved_yaml), body(via_overrides.resolved_yaml)) << text;
  // A list element the document does not have is an error, as for --set.
  Diagnostics bad;
  overrides_fragment(doc, {"lines.L9.x_pu=0.2"}, bad);
  EXPECT_FALSE(bad.empty());
}

// record.dt defaults by formulation (case_spec.hpp kEmtRecordDt): an EMT run records the
// waveforms; a dt the case gives is kept in either formulation.
TEST(CaseLoader, RecordIntervalDefaultsByFormulation) {
  EXPECT_DOUBLE_EQ(load_case_text(kMini, "in.yaml").record.dt, kPhasorRecordDt);
  EXPECT_DOUBLE_EQ(load_case_text(kMini, "in.yaml", {"simulation.formulation=emt"}).record.dt, kEmtRecordDt);
  EXPECT_DOUBLE_EQ(
      load_case_text(kMini + "record: {dt: 0.002}\n", "in.yaml", {"simulation.formulation=emt"}).record.dt,
      0.002);
  EXPECT_DOUBLE_EQ(load_case_text(kMini, "in.yaml", {"simulation.formulation=emt", "record.dt=5e-5"}).record.dt,
                   5e-5);
}
