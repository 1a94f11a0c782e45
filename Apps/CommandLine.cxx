// SPDX-License-Identifier: BSD-3-Clause
#include "CommandLine.h"

#include "vtkCrystalMeshDataSupport.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <regex>
#include <sys/resource.h>
#include <unistd.h>

namespace crystalmesh
{
namespace cli
{
namespace
{
std::string& Program()
{
  static std::string name = "crystalmesh";
  return name;
}

// The value of `flag` as a finite number, or a usage error.
double ParseNumber(const std::string& flag, const char* text)
{
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (!text[0] || *end || !std::isfinite(v))
  {
    Fail(flag + " needs a number, got '" + text + "'");
  }
  return v;
}

// `text` wrapped to lines of at most `width` characters, each after `indent`.
std::string Wrap(const std::string& text, size_t indent, size_t width)
{
  std::istringstream words(text);
  std::string word, line, out;
  while (words >> word)
  {
    if (!line.empty() && indent + line.size() + 1 + word.size() > width)
    {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return out + line;
}
}

//------------------------------------------------------------------------------
const std::string& ProgramName()
{
  return Program();
}

namespace
{
std::function<void(const std::string&)> PrintFailure;
std::function<void(int)> ExitProgram;

[[noreturn]] void Exit(int code)
{
  if (ExitProgram)
  {
    ExitProgram(code);
  }
  std::exit(code);
}
}

void SetEnding(std::function<void(const std::string&)> print, std::function<void(int)> exit)
{
  PrintFailure = std::move(print);
  ExitProgram = std::move(exit);
}

void Fail(const std::string& message, int code)
{
  const std::string line = Program() + ": " + message;
  if (PrintFailure)
  {
    PrintFailure(line);
  }
  else
  {
    std::cerr << line << std::endl;
  }
  Exit(code);
}

bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string Lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string NameOf(const Choices& choices, int value)
{
  for (const auto& c : choices)
  {
    if (c.second == value)
    {
      return c.first;
    }
  }
  return std::string();
}

Check<double> AtLeast(double min)
{
  return [min](double v) { return v >= min ? std::string() : "must be at least " + Show(min); };
}

Check<double> Positive()
{
  return [](double v) { return v > 0 ? std::string() : std::string("must be positive"); };
}

Check<double> Between(double min, double max)
{
  return [min, max](double v) {
    return v >= min && v <= max ? std::string()
                                : "must be between " + Show(min) + " and " + Show(max);
  };
}

//------------------------------------------------------------------------------
ArgumentParser::ArgumentParser(const std::string& program, const std::string& synopsis)
  : Synopsis(synopsis)
{
  Program() = program;
}

void ArgumentParser::Add(Option option)
{
  this->Options.push_back(std::move(option));
}

ArgumentParser::Option* ArgumentParser::Find(const std::string& flag)
{
  std::string name = flag;
  for (const auto& a : this->Aliases)
  {
    name = a.first == flag ? a.second : name;
  }
  for (Option& o : this->Options)
  {
    if (o.Flag == name)
    {
      return &o;
    }
  }
  return nullptr;
}

void ArgumentParser::Number(const std::string& flag, const std::string& metavar,
  const std::string& help, const std::string& shown, const std::function<void(double)>& set,
  const Check<double>& check)
{
  this->Add({ flag, metavar, help, shown,
    [flag, set, check](const char* text) {
      const double v = ParseNumber(flag, text);
      const std::string wrong = check ? check(v) : std::string();
      if (!wrong.empty())
      {
        Fail(flag + " " + wrong + ", got " + text);
      }
      set(v);
    },
    nullptr });
}

void ArgumentParser::Integer(const std::string& flag, const std::string& metavar,
  const std::string& help, const std::string& shown, const std::function<void(int)>& set,
  const Check<double>& check)
{
  this->Add({ flag, metavar, help, shown,
    [flag, set, check](const char* text) {
      const double v = ParseNumber(flag, text);
      if (v != std::floor(v) || std::abs(v) > 1e9)
      {
        Fail(flag + " needs an integer, got '" + text + "'");
      }
      const std::string wrong = check ? check(v) : std::string();
      if (!wrong.empty())
      {
        Fail(flag + " " + wrong + ", got " + text);
      }
      set(static_cast<int>(v));
    },
    nullptr });
}

void ArgumentParser::Text(const std::string& flag, const std::string& metavar,
  const std::string& help, const std::function<void(const std::string&)>& set)
{
  this->Add({ flag, metavar, help, "", [set](const char* text) { set(text); }, nullptr });
}

void ArgumentParser::Choice(const std::string& flag, const std::string& metavar,
  const std::string& help, const Choices& choices,
  const std::string& shown, const std::function<void(int)>& set)
{
  this->Add({ flag, metavar, help, shown,
    [flag, choices, set](const char* text) {
      std::string names;
      for (size_t k = 0; k < choices.size(); ++k)
      {
        if (choices[k].first == text)
        {
          set(choices[k].second);
          return;
        }
        names += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k].first;
      }
      Fail(flag + " must be " + names + ", got '" + text + "'");
    },
    nullptr });
}

void ArgumentParser::Switch(const std::string& flag, const std::string& help, const std::function<void()>& set)
{
  this->Add({ flag, "", help, "", nullptr, set });
}

void ArgumentParser::Alias(const std::string& also, const std::string& flag)
{
  this->Aliases.emplace_back(also, flag);
}

void ArgumentParser::Names(const std::string& property, const std::string& flag)
{
  this->Properties.emplace_back(property, flag);
}

//------------------------------------------------------------------------------
std::vector<std::string> ArgumentParser::Parse(int argc, char* argv[])
{
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help")
    {
      std::cout << this->Help();
      Exit(0);
    }
    if (a.empty() || a[0] != '-')
    {
      positional.push_back(a);
      continue;
    }
    Option* option = this->Find(a);
    if (!option)
    {
      Fail("unknown option '" + a + "' (see --help)");
    }
    if (!option->Take)
    {
      option->Set();
      continue;
    }
    if (i + 1 >= argc)
    {
      Fail(a + " needs a value (see --help)");
    }
    option->Take(argv[++i]);
  }
  return positional;
}

//------------------------------------------------------------------------------
std::string ArgumentParser::Help() const
{
  std::string out = this->Synopsis + this->Sections + "Options\n";
  for (const Option& o : this->Options)
  {
    std::string head = "  ";
    for (const auto& a : this->Aliases)
    {
      head += a.second == o.Flag ? a.first + ", " : "";
    }
    head += o.Flag + (o.Metavar.empty() ? "" : " " + o.Metavar);
    head += std::string(head.size() < 25 ? 25 - head.size() : 1, ' ');
    const std::string help = o.Help + (o.Shown.empty() ? "" : " (default " + o.Shown + ")");
    out += head + Wrap(help, 25, 80) + "\n";
  }
  return out + "  -h, --help             this text\n";
}

//------------------------------------------------------------------------------
std::string ArgumentParser::InFlags(const std::string& message) const
{
  std::string out = message;
  for (const auto& p : this->Properties)
  {
    std::smatch m;
    if (std::regex_search(out, m, std::regex("\\b" + p.first + "\\b")))
    {
      const size_t at = m.position(0) + m.length(0);
      out.insert(at, " (" + p.second + ")");
    }
  }
  return out;
}

//------------------------------------------------------------------------------
ProgressLine::ProgressLine()
  : Tty(isatty(2))
{
}

void ProgressLine::Begin(const std::string& stage)
{
  this->Stage = stage;
  this->LastShown = -1;
  this->Start = std::chrono::steady_clock::now();
  this->Show(0.0);
}

void ProgressLine::Show(double fraction)
{
  if (this->Quiet)
  {
    return;
  }
  const int pct = static_cast<int>(std::round(100 * std::clamp(fraction, 0.0, 1.0)));
  const int step = this->Tty ? 1 : 25;
  if (pct / step == this->LastShown / step && this->LastShown >= 0)
  {
    return;
  }
  this->LastShown = pct;
  std::cerr << (this->Tty ? "\r" : "") << Program() << ": " << this->Stage << " " << pct << "%"
            << (this->Tty ? "" : "\n") << std::flush;
}

double ProgressLine::End()
{
  const double s =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
  if (!this->Quiet)
  {
    if (this->Tty)
    {
      std::cerr << "\r" << Program() << ": " << this->Stage << " 100%";
    }
    std::cerr << (this->Tty ? "" : Program() + ": " + this->Stage) << " done in " << s << " s"
              << std::endl;
  }
  return s;
}

//------------------------------------------------------------------------------
bool Watch::PrintWarnings = true;

void Watch::Attach(vtkAlgorithm* algorithm)
{
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(this);
  cb->SetCallback([](vtkObject*, unsigned long event, void* client, void* data) {
    auto self = static_cast<Watch*>(client);
    if (event == vtkCommand::ProgressEvent)
    {
      self->Line->Show(*static_cast<double*>(data));
    }
    else if (event == vtkCommand::ErrorEvent)
    {
      self->Errors += (self->Errors.empty() ? "" : "\n") + self->Named(MessageText(data));
    }
    else if (Watch::PrintWarnings)
    {
      std::cerr << Program() << ": warning: " << self->Named(MessageText(data)) << std::endl;
    }
  });
  if (this->Line)
  {
    algorithm->AddObserver(vtkCommand::ProgressEvent, cb);
  }
  algorithm->AddObserver(vtkCommand::ErrorEvent, cb);
  if (this->CatchWarnings)
  {
    algorithm->AddObserver(vtkCommand::WarningEvent, cb);
  }
  // The executive repeats every failure as a dump of its request; the
  // algorithm's own message says it all.
  algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, vtkNew<vtkCallbackCommand>());
}

std::string Watch::Named(const std::string& message) const
{
  return this->Flags ? this->Flags->InFlags(message) : message;
}

void Watch::Run(vtkAlgorithm* algorithm, const std::string& what)
{
  this->Attach(algorithm);
  algorithm->Update();
  if (!this->Errors.empty())
  {
    Fail(what + ": " + this->Errors);
  }
}

//------------------------------------------------------------------------------
long PeakMemoryKiB()
{
  // VmHWM, not getrusage's ru_maxrss: that survives exec on Linux, so a
  // process started by a big parent would report the parent's peak.
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
  {
    if (line.rfind("VmHWM:", 0) == 0)
    {
      return std::atol(line.c_str() + 6);
    }
  }
  struct rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}
}
}
