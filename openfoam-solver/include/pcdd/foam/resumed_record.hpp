#pragma once
// pcddFoam's per-step record files (postProcessing/pcddFoam/*.dat) across a resume: the resumed
// run keeps what the earlier run wrote up to its start time and continues the file, so that a
// stopped-and-resumed run leaves the same file as an uninterrupted one (doc/restart.md). Lines
// of a time at or after the start (an earlier run that went on past it) are dropped: the file
// is the record of the run that continues from there. Plain C++ (no OpenFOAM types).
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace pcdd {
namespace foam {

struct ResumedRecord {
  bool found = false;              // the file existed
  std::vector<std::string> lines;  // comment lines and data lines of times < keep_below, in order
  std::vector<double> last_row;    // the numbers of the last kept data line (empty: none)
};

// Reads `path`; a data line is kept when its first number is < keep_below (the resumed run's
// start time plus half a step, against rounding in the printed times). The numbers are read
// back exactly: the files are written with 17 significant digits.
inline ResumedRecord read_resumed_record(const std::string& path, double keep_below) {
  ResumedRecord r;
  std::ifstream in(path);
  if (!in) return r;
  r.found = true;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      r.lines.push_back(line);
      continue;
    }
    std::vector<double> row;
    const char* p = line.c_str();
    for (;;) {
      char* end = nullptr;
      const double v = std::strtod(p, &end);
      if (end == p) break;
      row.push_back(v);
      p = end;
    }
    if (row.empty() || !(row[0] < keep_below)) continue;
    r.lines.push_back(line);
    r.last_row = std::move(row);
  }
  return r;
}

}  // namespace foam
}  // namespace pcdd
