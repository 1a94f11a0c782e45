// The command-line helpers both CrystalMesh programs share. Each program
// defines Fail() itself, so its messages carry its own name.
#ifndef CrystalMeshCLI_h
#define CrystalMeshCLI_h

#include <cmath>
#include <cstdlib>
#include <string>

/** Print "PROGRAM: message" to stderr and exit with `code` (2: bad usage or input). */
[[noreturn]] void Fail(const std::string& message, int code = 2);

/** The value of `flag` as a finite number, or a CLI error. */
inline double ParseNumber(const std::string& flag, const char* text)
{
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (!text[0] || *end || !std::isfinite(v))
  {
    Fail(flag + " needs a number, got '" + text + "'");
  }
  return v;
}

/** The value of `flag` as an integer (at most 1e9 in size), or a CLI error. */
inline int ParseInt(const std::string& flag, const char* text)
{
  const double v = ParseNumber(flag, text);
  if (v != std::floor(v) || std::abs(v) > 1e9)
  {
    Fail(flag + " needs an integer, got '" + text + "'");
  }
  return static_cast<int>(v);
}

inline bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

#endif
