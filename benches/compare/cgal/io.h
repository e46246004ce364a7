// Small readers shared by the CGAL peer programs of benches/compare/ (polardual project).
// Numbers are integers or p/q; they are read exactly (GMP) and handed to the kernel.
#pragma once
#include <gmpxx.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace peer {

[[noreturn]] inline void fail(const std::string& what) {
  std::cerr << "error: " << what << "\n";
  std::exit(2);
}

// An exact rational from "p", "p/q" or "+p"; exits with an error on anything else.
inline mpq_class rational(std::string s, const std::string& where) {
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  mpq_class q;
  if (s.empty() || q.set_str(s, 10) != 0) fail(where + ": not a number: " + s);
  if (q.get_den() == 0) fail(where + ": zero denominator");
  q.canonicalize();
  return q;
}

// The point rows (leading 1) of a cdd V-representation file, without the leading 1.
inline std::vector<std::vector<mpq_class>> read_ext(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path + ": cannot open");
  std::string line;
  bool begun = false;
  long rows = -1, cols = 0, lineno = 0;
  std::vector<std::vector<mpq_class>> out;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ss(line);
    std::string tok;
    if (!(ss >> tok) || tok[0] == '*') continue;
    if (!begun) {
      if (tok == "begin") begun = true;
      continue;
    }
    if (rows < 0) {
      rows = std::atol(tok.c_str());
      ss >> cols;
      continue;
    }
    if (tok == "end") break;
    std::string where = path + ":" + std::to_string(lineno);
    if (rational(tok, where) != 1) fail(where + ": only points (leading 1) are supported");
    std::vector<mpq_class> p;
    while (ss >> tok) p.push_back(rational(tok, where));
    if ((long)p.size() != cols - 1) fail(where + ": wrong number of entries");
    out.push_back(std::move(p));
  }
  if ((long)out.size() != rows) fail(path + ": row count differs from the header");
  return out;
}

}  // namespace peer
