// SPDX-License-Identifier: BSD-3-Clause
// What the CrystalMesh programs share: one argument parser (options bound to
// the filters' own setters, so the defaults --help prints are the filters',
// which are Core's), the progress line, the watch that turns a VTK error into
// the program's message, and the peak memory.
#ifndef CrystalMeshCommandLine_h
#define CrystalMeshCommandLine_h

#include <chrono>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

class vtkAlgorithm;

namespace crystalmesh
{
namespace cli
{
/** The program's name, for its messages ("crystalmesh"); set once by the ArgumentParser. */
const std::string& ProgramName();

/** Print "PROGRAM: message" to stderr and exit with `code` (2: bad usage or input). */
[[noreturn]] void Fail(const std::string& message, int code = 2);

/**
 * How Fail() prints its line and how Fail() and --help end the program
 * (std::cerr and std::exit when not set). crystalmesh-mpi ends the whole job
 * instead, so that no process is left waiting for one that has gone.
 * `exit` must not return.
 */
void SetEnding(std::function<void(const std::string& line)> print, std::function<void(int code)> exit);

bool EndsWith(const std::string& s, const std::string& tail);
std::string Lower(std::string s);

/** How a value is shown in --help and messages: numbers to 15 digits, no trailing zeros. */
template <typename T>
std::string Show(const T& value)
{
  std::ostringstream s;
  s.precision(15);
  s << value;
  return s.str();
}

/** The names an option with a fixed set of values takes, and their values. */
using Choices = std::vector<std::pair<std::string, int>>;
/** The name of `value` among `choices` (empty when none has it). */
std::string NameOf(const Choices& choices, int value);

/** A check of an option's value: empty when it is fine, else what is wrong ("must be at least 1"). */
template <typename T>
using Check = std::function<std::string(T)>;
Check<double> AtLeast(double min);
Check<double> Positive();
Check<double> Between(double min, double max);

/**
 * Options bound to setters: each option's text is parsed, checked and passed
 * on; its default is what the bound getter returns before parsing. --help
 * prints the synopsis, the sections and every option with its default.
 */
class ArgumentParser
{
public:
  ArgumentParser(const std::string& program, const std::string& synopsis);

  /** Text for --help before the options (INPUT, OUTPUT, ...). */
  void Section(const std::string& text) { this->Sections += text; }

  /** A number: `set` gets it after `check`; `shown` is the default --help prints ("" for none). */
  void Number(const std::string& flag, const std::string& metavar, const std::string& help,
    const std::string& shown, const std::function<void(double)>& set, const Check<double>& check = {});
  /** An integer (at most 1e9 in size). */
  void Integer(const std::string& flag, const std::string& metavar, const std::string& help,
    const std::string& shown, const std::function<void(int)>& set, const Check<double>& check = {});
  /** Text, taken as given. */
  void Text(const std::string& flag, const std::string& metavar, const std::string& help,
    const std::function<void(const std::string&)>& set);
  /** One of `choices` (name, value); `shown` names the default. */
  void Choice(const std::string& flag, const std::string& metavar, const std::string& help,
    const Choices& choices, const std::string& shown,
    const std::function<void(int)>& set);
  /** A flag without a value. */
  void Switch(const std::string& flag, const std::string& help, const std::function<void()>& set);
  /** `also` names the same option (e.g. "-o" for "--output"). */
  void Alias(const std::string& also, const std::string& flag);

  /**
   * The property of a filter an option sets: InFlags() adds the flag to that
   * name in a filter's message, which speaks in property names.
   */
  void Names(const std::string& property, const std::string& flag);

  /** Parse argv; --help prints Help() and exits 0; bad usage Fail()s. Positional arguments come back. */
  std::vector<std::string> Parse(int argc, char* argv[]);

  std::string Help() const;

  /** `message` with " (--flag)" after the first mention of each named property. */
  std::string InFlags(const std::string& message) const;

private:
  struct Option
  {
    std::string Flag, Metavar, Help, Shown;
    std::function<void(const char*)> Take; // null for a switch
    std::function<void()> Set;             // a switch's
  };
  Option* Find(const std::string& flag);
  void Add(Option option);

  std::string Synopsis, Sections;
  std::vector<Option> Options;
  std::vector<std::pair<std::string, std::string>> Aliases, Properties;
};

/**
 * One progress line per stage: updated in place on a terminal, at 25% steps
 * otherwise; End() prints the stage's time and returns it in seconds.
 */
struct ProgressLine
{
  std::string Stage;
  int LastShown = -1;
  bool Quiet = false;
  bool Tty;
  std::chrono::steady_clock::time_point Start;

  ProgressLine();
  void Begin(const std::string& stage);
  void Show(double fraction);
  double End();
};

/**
 * Watches an algorithm: its progress goes to a ProgressLine (when there is
 * one), its errors are kept for the program's message instead of VTK's raw
 * output, and the executive's repeat of a failure is silenced.
 */
struct Watch
{
  ProgressLine* Line = nullptr;
  std::string Errors;
  // Warnings go to stderr as "PROGRAM: warning: ..." when set (else VTK prints them).
  bool CatchWarnings = false;
  // Whether this process prints the warnings it catches: under MPI every
  // process meshes the same and warns the same, and rank 0 says it once.
  static bool PrintWarnings;
  // When set, errors and caught warnings name the flags of the properties they name.
  const ArgumentParser* Flags = nullptr;

  void Attach(vtkAlgorithm* algorithm);
  /** Update `algorithm`; Fail(what + ": " + its errors) if it reported any. */
  void Run(vtkAlgorithm* algorithm, const std::string& what);
  std::string Named(const std::string& message) const;
};

/** The high-water mark of this process's resident memory, in KiB. */
long PeakMemoryKiB();
}
}

#endif
