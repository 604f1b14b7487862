// Reads back an FST file a wrapper's trace_to() wrote: the header block FST files start with
// (times, scope and signal counts, time unit) and, when GTKWave's fst2vcd is installed, the
// signal names it declares. CI need not have GTKWave: without it only the header is checked.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace rg1::rtl::test {

struct FstHeader {
  uint64_t start_time = 0, end_time = 0, scopes = 0, vars = 0;
  int timescale = 0;  // power of ten of a second: -9 is ns
};

inline uint64_t be64(const unsigned char* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = v << 8 | p[i];
  return v;
}

// The header block (type 0): big-endian start and end time at bytes 9 and 17, an endianness
// double, memory used, then scope and variable counts at 41 and 49; the time unit at byte 73.
inline bool read_fst_header(const std::string& path, FstHeader& h) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  unsigned char b[74];
  const size_t got = std::fread(b, 1, sizeof b, f);
  std::fclose(f);
  if (got != sizeof b || b[0] != 0) return false;
  h.start_time = be64(b + 9);
  h.end_time = be64(b + 17);
  h.scopes = be64(b + 41);
  h.vars = be64(b + 49);
  h.timescale = static_cast<signed char>(b[73]);
  return true;
}

inline bool have_fst2vcd() { return std::system("command -v fst2vcd > /dev/null 2>&1") == 0; }

// The `$var` lines fst2vcd prints for the file.
inline std::vector<std::string> fst_var_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::FILE* p = popen(("fst2vcd -f '" + path + "' 2>/dev/null").c_str(), "r");
  if (!p) return lines;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) {
    const std::string l(buf);
    if (l.rfind("$var", 0) == 0) lines.push_back(l);
    if (l.rfind("$enddefinitions", 0) == 0) break;
  }
  while (std::fgets(buf, sizeof buf, p)) {
  }
  pclose(p);
  return lines;
}

// The file is an FST whose last dump is the rising edge of clock `clocks - 1` (fst_wave.h: 10 ns
// a clock, the edge at +5 ns) and, with fst2vcd, declares every one of `signals`.
inline void expect_fst(const std::string& path, uint64_t clocks, const std::vector<std::string>& signals) {
  FstHeader h;
  ASSERT_TRUE(read_fst_header(path, h)) << path << " is not an FST file";
  EXPECT_EQ(h.timescale, -9);
  EXPECT_EQ(h.start_time, 0u);
  ASSERT_GT(clocks, 0u);
  EXPECT_EQ(h.end_time, 10 * (clocks - 1) + 5);
  EXPECT_GT(h.scopes, 0u);
  EXPECT_GE(h.vars, signals.size());
  if (!have_fst2vcd()) return;  // GTKWave not installed: the header is all we can read
  const std::vector<std::string> vars = fst_var_lines(path);
  for (const std::string& s : signals) {
    bool found = false;
    for (const std::string& v : vars) found = found || v.find(" " + s + " ") != std::string::npos;
    EXPECT_TRUE(found) << path << " has no signal " << s;
  }
}

}  // namespace rg1::rtl::test
