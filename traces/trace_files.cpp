#include "traces/trace_files.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <zlib.h>

namespace rg1::traces {

bool wants_gzip(const std::string& path) { return path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0; }

std::string plain_path(const std::string& path) { return wants_gzip(path) ? path + ".part" : path; }

void finish_file(const std::string& path) {
  if (!wants_gzip(path)) return;
  const std::string plain = plain_path(path);
  std::ifstream in(plain, std::ios::binary);
  gzFile out = gzopen(path.c_str(), "wb6");
  if (!in || !out) {
    if (out) gzclose(out);
    throw std::runtime_error("cannot write " + path);
  }
  std::vector<char> buf(1 << 16);
  bool ok = true;
  while (ok && in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto n = static_cast<unsigned>(in.gcount());
    if (n > 0) ok = gzwrite(out, buf.data(), n) == static_cast<int>(n);
  }
  ok = gzclose(out) == Z_OK && ok;
  in.close();
  std::remove(plain.c_str());
  if (!ok) throw std::runtime_error("cannot write " + path);
}

std::string read_file(const std::string& path) {
  gzFile in = gzopen(path.c_str(), "rb");
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string text;
  std::vector<char> buf(1 << 16);
  int n = 0;
  while ((n = gzread(in, buf.data(), static_cast<unsigned>(buf.size()))) > 0) text.append(buf.data(), static_cast<size_t>(n));
  const bool ok = n == 0;
  gzclose(in);
  if (!ok) throw std::runtime_error("cannot read " + path + " (a damaged gzip file?)");
  return text;
}

std::vector<std::string> split_select(const std::string& list) {
  std::vector<std::string> v;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) v.push_back(item);
  return v;
}

bool selected(const std::vector<std::string>& select, const std::string& name) {
  if (select.empty()) return true;
  for (const std::string& s : select)
    if (name.compare(0, s.size(), s) == 0) return true;
  return false;
}

}  // namespace rg1::traces
