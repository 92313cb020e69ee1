// tcsim import end to end: a MATPOWER file to a case that the other commands accept, and the
// exit codes and messages of bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_helpers.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tcsim::test;

TEST(ImportCli, MatpowerCaseBecomesARunnableCase) {
  const std::string dir = fresh_dir("import_case9");
  const auto r =
      run_cli("import tests/io/data/matpower/case9.m --f-hz 60 --out " + dir + "/case9.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("9 buses, 9 lines, 0 transformers, 3 loads, 0 shunts, 3 generators"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("case9.m:55: mpc.gencost"), std::string::npos)
      << r.err;                                                       // warned, with its line
  EXPECT_EQ(r.err.find("no frequency"), std::string::npos) << r.err;  // --f-hz given
  const auto v = run_cli("validate " + dir + "/case9.yaml");
  EXPECT_EQ(v.code, 0) << v.err;
  const auto pf = run_cli("powerflow " + dir + "/case9.yaml --out " + dir + "/pf");
  EXPECT_EQ(pf.code, 0) << pf.err;
  EXPECT_TRUE(fs::exists(dir + "/pf/buses.csv"));
}

TEST(ImportCli, BadInputIsExitCodeOneAndWritesNothing) {
  const std::string dir = fresh_dir("import_bad");
  fs::create_directories(dir);
  std::ofstream(dir + "/bad.m")
      << "function mpc = bad\nmpc.baseMVA = 100;\nmpc.bus = [\n1 3 0 0 0 0 1 1 0 230 1 1.1 "
         "0.9\n];\n"
         "mpc.gen = [\n1 0 0 9 -9 1 100 1 9 0\n];\nmpc.branch = [\n1 1 0 0 0 0 0 0 0 0 1\n];\n";
  const auto bad = run_cli("import " + dir + "/bad.m --out " + dir + "/bad.yaml");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("bad.m:10: mpc.branch(1).x: zero impedance"), std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad.yaml"));

  const auto missing = run_cli("import " + dir + "/none.m --out " + dir + "/x.yaml");
  EXPECT_EQ(missing.code, 1);
  EXPECT_NE(missing.err.find("none.m: cannot open"), std::string::npos) << missing.err;

  const auto unknown = run_cli("import " + dir + "/net.psse --out " + dir + "/x.yaml");
  EXPECT_EQ(unknown.code, 1);
  EXPECT_NE(unknown.err.find("unknown file type '.psse'"), std::string::npos) << unknown.err;

  const auto no_out = run_cli("import tests/io/data/matpower/case9.m");
  EXPECT_EQ(no_out.code, 1);
}

TEST(ImportCli, PsseRawCaseBecomesARunnableCase) {
  const std::string dir = fresh_dir("import_ieee14");
  const auto r = run_cli("import cases/psse/ieee14.raw --out " + dir + "/ieee14.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("14 buses, 16 lines, 4 transformers, 11 loads, 2 shunts, 5 generators"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("ieee14.raw:88: switched shunt at bus 9"), std::string::npos) << r.err;
  const auto pf = run_cli("powerflow " + dir + "/ieee14.yaml --out " + dir + "/pf");
  EXPECT_EQ(pf.code, 0) << pf.err;
  EXPECT_TRUE(fs::exists(dir + "/pf/buses.csv"));
}

TEST(ImportCli, BadRawIsExitCodeOneWithLineAndField) {
  const std::string dir = fresh_dir("import_bad_raw");
  fs::create_directories(dir);
  std::ofstream(dir + "/bad.raw") << "0, 100.0, 33, 0, 1, 60.0\nT\n\n1,'A',230.0,3,1,1,1,1.0,0.0\n"
                                     "2,'B',230.0,1,1,1,1,1.0,0.0\n0\n0\n0\n"
                                     "1,'1',0,0,99,-99,1.0,0,100\n0\n1,2,'1',0.01,0.1,-0.5\n0\nQ\n";
  const auto bad = run_cli("import " + dir + "/bad.raw --out " + dir + "/bad.yaml");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("bad.raw:11: branch B: negative charging"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad.yaml"));
}

TEST(ImportCli, PsseRawWithDyrWritesTheDynamicBlocks) {
  const std::string dir = fresh_dir("import_kundur_dyr");
  const auto r = run_cli("import cases/psse/kundur.raw cases/psse/kundur_full.dyr --out " + dir +
                         "/kundur.yaml");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("4 generators, 4 machine, 4 exciter, 4 governor models"), std::string::npos)
      << r.out;
  EXPECT_EQ(r.err.find("EXDC2"), std::string::npos) << r.err;  // imported, no warning
  const std::string yaml = slurp(dir + "/kundur.yaml");
  EXPECT_NE(yaml.find("# kundur_full.dyr:1-3: 1 'GENROU' 1 8.0000"), std::string::npos);
  EXPECT_NE(yaml.find("# kundur_full.dyr:8-9: 1 'TGOV1' 1 0.50000E-01"), std::string::npos);
  EXPECT_NE(yaml.find("# kundur_full.dyr:4-7: 1 'EXDC2 ' 1 0.20000E-01"), std::string::npos);
  // The same import in memory: validate (every check of run before integrating) takes the RAW
  // file with --dyr, and --dyr on a YAML case is a usage error.
  const auto v = run_cli("validate cases/psse/kundur.raw --dyr cases/psse/kundur_full.dyr -q");
  EXPECT_EQ(v.code, 0) << v.err;
  const auto w = run_cli("validate " + dir + "/kundur.yaml --dyr cases/psse/kundur_full.dyr");
  EXPECT_EQ(w.code, 1);
  EXPECT_NE(w.err.find("--dyr goes with a PSS/E RAW file"), std::string::npos) << w.err;
  const auto bad = run_cli("validate cases/psse/kundur.raw --dyr " + dir + "/none.dyr");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("none.dyr': no such file"), std::string::npos) << bad.err;
}

}  // namespace
