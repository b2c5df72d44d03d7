#pragma once
// Reading `keyword value ...` arguments of pcdd's LIGGGHTS styles. Every failure ends in
// LIGGGHTS' error->all with a message that names the style and the keyword, so that a user
// sees e.g. "fix porosity/kernel: keyword 'h' expects a number, got 'abc'".
#include <string>

namespace LAMMPS_NS {
class Error;
class LAMMPS;
}  // namespace LAMMPS_NS

namespace pcdd::liggghts {

class KeywordReader {
 public:
  // style: e.g. "fix cohesion/hamaker"; arg[first..narg) are the keyword arguments.
  KeywordReader(LAMMPS_NS::Error* error, std::string style, int narg, char** arg, int first);

  bool done() const { return next_ >= narg_; }
  // The next keyword (advances past it).
  std::string keyword();
  // Values belonging to keyword `kw` (advance past them).
  std::string word(const std::string& kw);
  // Real keywords: finite numbers only (nan, inf and overflowing literals such as 1e999 are
  // refused, naming the keyword), so no non-finite value reaches the physics.
  double number(const std::string& kw);
  double positive(const std::string& kw);      // > 0
  double non_negative(const std::string& kw);  // >= 0
  // Integer keywords: a whole decimal integer within [lo, hi]; the default range is that of
  // int, which is what LIGGGHTS stores them in (Fix::nevery ...): 2^32 or 3e9 must not wrap
  // to 0 or a negative number. The error names the keyword and the range.
  long integer(const std::string& kw, long lo = kIntMin, long hi = kIntMax);
  long positive_integer(const std::string& kw);  // in [1, INT_MAX]

  static constexpr long kIntMin = -2147483647L - 1;
  static constexpr long kIntMax = 2147483647L;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  const char* take(const std::string& kw);

  LAMMPS_NS::Error* error_;
  std::string style_;
  int narg_;
  char** arg_;
  int next_;
};

// error->all with a message built at run time. The text is kept in static storage because
// the distribution's error->all may unwind (it throws in some builds and prints the message
// again from the handler), which would leave a pointer into a destroyed std::string.
[[noreturn]] void fatal(LAMMPS_NS::Error* error, const std::string& message);

// error->one, for a failure only the calling process knows of. LIGGGHTS' error->one ends in
// MPI_Abort without flushing, which loses a buffered screen (a pipe) and log: the message is
// written and flushed here first (on a terminal it may then show twice).
[[noreturn]] void fatal_one(LAMMPS_NS::LAMMPS* lmp, const std::string& message);

// Strict conversions (whole string, finite); false if `text` is not such a number.
bool to_double(const char* text, double& value);
bool to_long(const char* text, long& value);

}  // namespace pcdd::liggghts
