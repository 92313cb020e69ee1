// PSS/E DYR reader: records onto the generators of a RAW network, field by field against the
// files of cases/psse/ (ANDES distribution, see its README), and the errors and warnings of
// hand-written records.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "import_test_helpers.hpp"
#include "io/case_loader.hpp"
#include "io/psse_dyr.hpp"
#include "io/psse_raw.hpp"

namespace tcsim::io {
namespace {

using test::by_id;
using test::has_warning;
namespace fs = std::filesystem;

const std::string kSystems = std::string(TCSIM_SOURCE_DIR) + "/cases/psse/";

// A DYR file written for one test, beside its own copy of the Kundur RAW file.
std::string write_dyr(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(TCSIM_BINARY_DIR) / "test_out" / "psse_dyr";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

ImportedNetwork kundur_with(const std::string& dyr_path) {
  ImportedNetwork n = read_psse_raw(kSystems + "kundur.raw");
  read_psse_dyr(dyr_path, n);
  return n;
}

std::string errors_of(const std::string& dyr_path) {
  try {
    kundur_with(dyr_path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PsseDyr, TableRowsNameFieldsTheirStructsHave) {
  // A misspelt kDyrFields entry would only show when a file uses the model: check every row.
  std::set<std::string> models;
  for (const DyrModel& m : dyr_models()) {
    EXPECT_TRUE(models.insert(m.model).second) << m.model << " twice";
    EXPECT_EQ(m.model, [&] {
      std::string u = m.model;
      for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      return u;
    }());
    for (const auto& f : m.fields) {
      if (f.empty()) continue;
      EXPECT_NE(std::find(m.keys.begin(), m.keys.end(), f), m.keys.end())
          << m.model << ": kDyrFields names '" << f << "', not a key of " << m.block;
    }
    if (m.role != DyrRole::Machine) continue;
    for (const char* k : {"S_mva", "V_kv", "Ra_pu"})
      EXPECT_NE(std::find(m.keys.begin(), m.keys.end(), k), m.keys.end()) << m.model << " " << k;
  }
  EXPECT_TRUE(models.count("GENROU"));
}

TEST(PsseDyr, KundurGenrouFieldByField) {
  const std::string dyr = kSystems + "kundur_full.dyr";
  const ImportedNetwork n = kundur_with(dyr);
  const auto& g1 = by_id(n.spec.generators, "1_1");
  ASSERT_TRUE(g1.machine_genrou);
  // kundur_full.dyr:1-3: 1 'GENROU' 1 8.0000 0.30000E-01 0.40000 0.50000E-01 6.5000 0.0000
  //   1.8000 1.7000 0.30000 0.55000 0.25000 0.60000E-01 0.0000 0.0000 /
  const auto& m = *g1.machine_genrou;
  EXPECT_EQ(m.Tdo_p_s, 8.0);
  EXPECT_EQ(m.Tdo_pp_s, 0.03);
  EXPECT_EQ(m.Tqo_p_s, 0.4);
  EXPECT_EQ(m.Tqo_pp_s, 0.05);
  EXPECT_EQ(m.H_s, 6.5);
  EXPECT_EQ(m.D_pu, 0.0);
  EXPECT_EQ(m.Xd_pu, 1.8);
  EXPECT_EQ(m.Xq_pu, 1.7);
  EXPECT_EQ(m.Xd_p_pu, 0.3);
  EXPECT_EQ(m.Xq_p_pu, 0.55);
  EXPECT_EQ(m.Xd_pp_pu, 0.25);
  EXPECT_EQ(m.Xl_pu, 0.06);
  EXPECT_EQ(m.S10, 0.0);
  EXPECT_EQ(m.S12, 0.0);
  EXPECT_EQ(m.S_mva, 900);  // RAW MBASE
  EXPECT_EQ(m.V_kv, 20);    // bus 1's BASKV
  EXPECT_EQ(m.Ra_pu, 0);    // RAW ZR
  EXPECT_EQ(by_id(n.spec.generators, "3_1").machine_genrou->H_s, 6.175);
  for (const auto& g : n.spec.generators) EXPECT_TRUE(g.machine_genrou) << g.id;
  // The EXDC2 exciters, in the CON order of ESDC2A (exciter_dc_params.hpp):
  // kundur_full.dyr:4-7: 1 'EXDC2 ' 1 0.02 20 0.02 1 1 5.2 -4.16 1 0.83 0.0754 1.246 0 0 0 1 1 /
  for (const auto& g : n.spec.generators) EXPECT_TRUE(g.exciter_exdc2) << g.id;
  const auto& e = *g1.exciter_exdc2;
  EXPECT_EQ(e.TR, 0.02);
  EXPECT_EQ(e.KA, 20);
  EXPECT_EQ(e.TA, 0.02);
  EXPECT_EQ(e.TB, 1);
  EXPECT_EQ(e.TC, 1);
  EXPECT_EQ(e.VRMAX, 5.2);
  EXPECT_EQ(e.VRMIN, -4.16);
  EXPECT_EQ(e.KE, 1);
  EXPECT_EQ(e.TE, 0.83);
  EXPECT_EQ(e.KF, 0.0754);
  EXPECT_EQ(e.TF1, 1.246);
  EXPECT_EQ(e.E1, 0);
  EXPECT_EQ(e.SE1, 0);
  EXPECT_EQ(e.E2, 1);
  EXPECT_EQ(e.SE2, 1);
  EXPECT_EQ(e.saturation_se1_zero, "none");
  for (int line : {4, 13, 22, 31})
    EXPECT_FALSE(has_warning(n, dyr + ":" + std::to_string(line) + ":", "EXDC2"));
  // ANDES's event record is not a model.
  EXPECT_TRUE(has_warning(n, dyr + ":37:", "'Toggle'"));
}

TEST(PsseDyr, WrittenCaseTracesEachBlockToItsRecordAndLoadsBack) {
  const ImportedNetwork n = kundur_with(kSystems + "kundur_full.dyr");
  const std::string yaml = write_case_yaml(n);
  // The machine block's line carries its record's source.
  const auto at = yaml.find("machine_genrou: {");
  ASSERT_NE(at, std::string::npos);
  const std::string line = yaml.substr(at, yaml.find('\n', at) - at);
  EXPECT_NE(line.find("# kundur_full.dyr:1-3: 1 'GENROU' 1 8.0000 0.30000E-01"), std::string::npos)
      << line;
  const CaseSpec back = load_case_text(yaml, "kundur.yaml");
  const auto& g = by_id(back.generators, "2_1");
  ASSERT_TRUE(g.machine_genrou);
  EXPECT_EQ(g.machine_genrou->Xq_p_pu, 0.55);
  EXPECT_EQ(g.machine_genrou->S_mva, 900);
  EXPECT_EQ(back.generators.size(), n.spec.generators.size());
}

TEST(PsseDyr, ExtendsImportsRawAndDyrInMemory) {
  const fs::path dir = fs::path(TCSIM_BINARY_DIR) / "test_out" / "psse_dyr";
  fs::create_directories(dir);
  const std::string rel = fs::relative(kSystems, dir).string();
  const std::string text = "extends: [" + rel + "/kundur.raw, " + rel +
                           "/kundur_full.dyr]\n"
                           "simulation: {t_end: 2}\n";
  const CaseSpec c = load_case_text(text, (dir / "fault.yaml").string());
  EXPECT_EQ(c.buses.size(), 10u);
  ASSERT_TRUE(by_id(c.generators, "4_1").machine_genrou);
  EXPECT_EQ(c.simulation.t_end, 2);
  EXPECT_FALSE(c.import_warnings.empty());  // ANDES's 'Toggle' record, among others
  // A DYR file without its RAW file before it is an error naming the extends entry.
  try {
    load_case_text("extends: [" + rel + "/kundur_full.dyr]\n", (dir / "bad.yaml").string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:1:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("right after the .raw file"), std::string::npos);
  }
}

// Eight GENROU values, continued over lines with comments after the '/' of other records.
const char* kGenrou1 =
    "  1 'GENROU' 1  8.0 0.03 0.4 0.05 6.5 0.0 1.8 1.7 0.3 0.55 0.25 0.06 0.0 0.0 / machine 1\n";

TEST(PsseDyr, RecordsSpanLinesAndCommentsAreIgnored) {
  const std::string p = write_dyr("span.dyr",
                                  "@! a PSS/E 34 comment line\n"
                                  "  2 'GENROU' '1 ' 8.0 0.03 0.4 0.05   / comment after data? no: "
                                  "this ends the record\n");
  // The '/' on line 2 ends a record of 4 values: an error with that line.
  const std::string e = errors_of(p);
  EXPECT_NE(e.find("span.dyr:2: GENROU: GENROU takes 14 values"), std::string::npos) << e;
  EXPECT_NE(e.find("the record has 4"), std::string::npos) << e;

  const std::string ok = write_dyr("span_ok.dyr",
                                   "  2, 'GENROU', 1,  8.0, 0.03, 0.4, 0.05,\n"
                                   "      6.5 0.0 1.8 1.7   0.3\n"
                                   "\n"
                                   "      0.55 0.25 0.06 0.1 0.3 / GENROU of bus 2 / more text\n");
  const ImportedNetwork n = kundur_with(ok);
  const auto& g = by_id(n.spec.generators, "2_1");
  ASSERT_TRUE(g.machine_genrou);
  EXPECT_EQ(g.machine_genrou->Xd_p_pu, 0.3);
  EXPECT_EQ(g.machine_genrou->S12, 0.3);
  EXPECT_EQ(n.generator_block_src[1].at(0).second.rfind("span_ok.dyr:1-4: 2 'GENROU' 1 8.0", 0),
            0u);
  // The three generators without a machine model are named in a warning each.
  EXPECT_TRUE(has_warning(n, ok + ":", "generator 1_1 has no machine model"));
  EXPECT_FALSE(has_warning(n, ok + ":", "generator 2_1 has no machine model"));
}

TEST(PsseDyr, ErrorsNameFileLineAndWhat) {
  // Unknown bus, bus without that machine, a second machine model, a value out of its range.
  const std::string p =
      write_dyr("errors.dyr",
                std::string(kGenrou1) +
                    " 99 'GENROU' 1  8.0 0.03 0.4 0.05 6.5 0.0 1.8 1.7 0.3 0.55 0.25 0.06 0 0 /\n"
                    "  3 'GENROU' 2  8.0 0.03 0.4 0.05 6.5 0.0 1.8 1.7 0.3 0.55 0.25 0.06 0 0 /\n"
                    "  1 'GENSAL' 1  8.0 0.03 0.05 6.5 0.0 1.8 1.7 0.3 0.25 0.06 0 0 /\n"
                    "  4 'GENROU' 1  8.0 0.03 0.4 0.05 -6.5 0.0 1.8 1.7 0.3 0.55 0.25 0.06 0 0 /\n"
                    "  2 'GENROU' 1  8.0 x 0.4 0.05 6.5 0.0 1.8 1.7 0.3 0.55 0.25 0.06 0 0 /\n");
  const std::string e = errors_of(p);
  EXPECT_NE(e.find("errors.dyr:2: GENROU: bus 99 is not in the network"), std::string::npos) << e;
  EXPECT_NE(e.find("errors.dyr:3: GENROU: bus 3 has no in-service generator '2'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("errors.dyr:4: GENSAL: generator 1_1 already has a machine GENROU"),
            std::string::npos)
      << e;
  // The range of H_s is the params struct's: the strict reader's message, at the value's column.
  EXPECT_NE(e.find("errors.dyr:5:35: generators[4_1].machine_genrou.H_s:"), std::string::npos) << e;
  EXPECT_NE(e.find("errors.dyr:6: GENROU: value 2 ('x', Tdo_pp_s) is not a number"),
            std::string::npos)
      << e;
}

TEST(PsseDyr, UnsupportedModelsAndUnusedValuesAreWarnings) {
  const std::string p = write_dyr("warn.dyr", std::string(kGenrou1) +
                                                  "  1 'HYGOV' 1  0.05 0.3 5 0.05 0.5 0.2 1 0 1.2 "
                                                  "1 0.5 0.08 0 /\n"
                                                  "  1 'XYZ9' 1 1 2 3 /\n"
                                                  "  1 'USRMDL' 1 'ABC' 1 2 /\n");
  const ImportedNetwork n = kundur_with(p);
  EXPECT_TRUE(
      has_warning(n, p + ":2:", "model HYGOV (governor) of generator 1_1 is not supported"));
  EXPECT_TRUE(has_warning(n, p + ":2:", "constant mechanical power"));
  EXPECT_TRUE(has_warning(n, p + ":3:", "model XYZ9 (kind unknown)"));
  EXPECT_TRUE(has_warning(n, p + ":4:", "model USRMDL"));
  EXPECT_TRUE(by_id(n.spec.generators, "1_1").machine_genrou);
}

}  // namespace
}  // namespace tcsim::io
