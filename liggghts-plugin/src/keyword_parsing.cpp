#include "keyword_parsing.hpp"

#include <mpi.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "error.h"
#include "lammps.h"
#include "pcdd/number_text.hpp"

namespace pcdd::liggghts {

bool to_double(const char* text, double& value) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text, &end);
  return errno == 0 && *end == '\0' && std::isfinite(value);
}

bool to_long(const char* text, long& value) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtol(text, &end, 10);
  return errno == 0 && *end == '\0';
}

KeywordReader::KeywordReader(LAMMPS_NS::Error* error, std::string style, int narg, char** arg,
                             int first)
    : error_(error), style_(std::move(style)), narg_(narg), arg_(arg), next_(first) {}

void fatal(LAMMPS_NS::Error* error, const std::string& message) {
  static std::string text;
  text = message;
  error->all(FLERR, text.c_str());
  std::abort();  // error->all does not return; keeps [[noreturn]] honest
}

void fatal_one(LAMMPS_NS::LAMMPS* lmp, const std::string& message) {
  static std::string text;
  text = message;
  int me = 0;
  MPI_Comm_rank(lmp->world, &me);
  for (FILE* f : {lmp->screen, lmp->logfile})
    if (f) {
      std::fprintf(f, "ERROR on proc %d: %s\n", me, text.c_str());
      std::fflush(f);
    }
  lmp->error->one(FLERR, text.c_str());
  std::abort();  // error->one does not return
}

void KeywordReader::fail(const std::string& message) const { fatal(error_, style_ + ": " + message); }

std::string KeywordReader::keyword() { return arg_[next_++]; }

const char* KeywordReader::take(const std::string& kw) {
  if (next_ >= narg_) fail("keyword '" + kw + "' needs a value");
  return arg_[next_++];
}

std::string KeywordReader::word(const std::string& kw) { return take(kw); }

namespace {
std::string range_text(long lo, long hi) {
  return "from " + std::to_string(lo) + " to " + std::to_string(hi);
}
}  // namespace

double KeywordReader::number(const std::string& kw) {
  const char* text = take(kw);
  double value = 0.0;
  if (to_double(text, value)) return value;
  // strtod reads "nan", "inf" and overflows to inf: a number, but not one the physics can use.
  char* end = nullptr;
  std::strtod(text, &end);
  if (*text != '\0' && *end == '\0')
    fail("keyword '" + kw + "' expects a finite number, got '" + std::string(text) + "'");
  fail("keyword '" + kw + "' expects a number, got '" + std::string(text) + "'");
}

double KeywordReader::positive(const std::string& kw) {
  const double value = number(kw);
  if (!(value > 0.0))
    fail("keyword '" + kw + "' must be positive, got " + number_text(value));
  return value;
}

double KeywordReader::non_negative(const std::string& kw) {
  const double value = number(kw);
  if (value < 0.0)
    fail("keyword '" + kw + "' must not be negative, got " + number_text(value));
  return value;
}

long KeywordReader::integer(const std::string& kw, long lo, long hi) {
  const char* text = take(kw);
  long value = 0;
  // Not an integer literal, or beyond even long (strtol saturates and sets ERANGE): "3e9" is
  // refused here too rather than read as 3.
  if (!to_long(text, value))
    fail("keyword '" + kw + "' expects an integer " + range_text(lo, hi) + ", got '" +
         std::string(text) + "'");
  if (value < lo || value > hi) {
    if (lo == 1 && hi == kIntMax)
      fail("keyword '" + kw + "' must be a positive integer (" + range_text(lo, hi) +
           "), got " + std::string(text));
    fail("keyword '" + kw + "' must be an integer " + range_text(lo, hi) + ", got " +
         std::string(text));
  }
  return value;
}

long KeywordReader::positive_integer(const std::string& kw) { return integer(kw, 1, kIntMax); }

}  // namespace pcdd::liggghts
