// libFuzzer target for the case loader: any bytes must load or raise InputError; never crash,
// overflow the stack, leak or throw anything else (built with ASan/UBSan by cmake/fuzz.cmake).
// Leading lines "--set path=value" become overrides, so the override parser is fuzzed too.
// A case that loads must load again from its own resolved YAML to the same resolved YAML.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "io/case_loader.hpp"

using namespace tcsim::io;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  while (text.rfind("--set ", 0) == 0) {
    std::size_t nl = text.find('\n');
    overrides.push_back(text.substr(6, nl == std::string::npos ? std::string::npos : nl - 6));
    text = nl == std::string::npos ? std::string() : text.substr(nl + 1);
  }
  CaseSpec spec;
  try {
    // A name in a directory that does not exist keeps relative `extends:` from reading files.
    spec = load_case_text(text, "/nonexistent-fuzz-dir/case.yaml", overrides);
  } catch (const InputError&) {
    return 0;
  }
  try {
    CaseSpec again = load_case_text(spec.resolved_yaml, "/nonexistent-fuzz-dir/resolved.yaml");
    auto body = [](const std::string& s) { return s.substr(s.find('\n')); };
    if (body(again.resolved_yaml) != body(spec.resolved_yaml)) {
      std::fprintf(stderr, "resolved YAML is not a fixed point:\n%s\n---\n%s\n", spec.resolved_yaml.c_str(),
                   again.resolved_yaml.c_str());
      std::abort();
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "resolved YAML does not reload:\n%s\n%s\n", spec.resolved_yaml.c_str(), e.what());
    std::abort();
  }
  return 0;
}
