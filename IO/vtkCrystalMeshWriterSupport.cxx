// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCrystalMeshWriterSupport.h"

#include <algorithm>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

namespace crystalmesh
{
namespace
{
constexpr std::size_t FlushSize = 1 << 20;
}

//------------------------------------------------------------------------------
TextFile::~TextFile()
{
  if (this->File)
  {
    std::fclose(this->File);
  }
}

//------------------------------------------------------------------------------
bool TextFile::Open(const std::string& path, std::string& error)
{
  this->Path = path;
  this->File = std::fopen(path.c_str(), "wb");
  if (!this->File)
  {
    error = "cannot write '" + path + "': " + std::strerror(errno) +
      "; check that its folder exists and is writable";
    return false;
  }
  this->Buffer.reserve(FlushSize + 256);
  return true;
}

//------------------------------------------------------------------------------
void TextFile::Flush()
{
  if (this->File && !this->Errno && !this->Buffer.empty() &&
    std::fwrite(this->Buffer.data(), 1, this->Buffer.size(), this->File) != this->Buffer.size())
  {
    this->Errno = errno ? errno : EIO;
  }
  this->Buffer.clear();
}

//------------------------------------------------------------------------------
TextFile& TextFile::operator<<(const char* text)
{
  this->Buffer += text;
  if (this->Buffer.size() > FlushSize)
  {
    this->Flush();
  }
  return *this;
}

//------------------------------------------------------------------------------
TextFile& TextFile::operator<<(const std::string& text)
{
  return *this << text.c_str();
}

//------------------------------------------------------------------------------
TextFile& TextFile::operator<<(char c)
{
  this->Buffer += c;
  return *this;
}

//------------------------------------------------------------------------------
TextFile& TextFile::Integer(long long v)
{
  char text[32];
  const auto end = std::to_chars(text, text + sizeof(text), v).ptr;
  this->Buffer.append(text, end);
  return *this;
}

//------------------------------------------------------------------------------
TextFile& TextFile::operator<<(double v)
{
  // Shortest round-trip form; "-0" as "0" so no reader trips on a sign.
  if (v == 0)
  {
    v = 0;
  }
  char text[64];
  const auto end = std::to_chars(text, text + sizeof(text), v).ptr;
  this->Buffer.append(text, end);
  return *this;
}

//------------------------------------------------------------------------------
bool TextFile::Close(std::string& error)
{
  this->Flush();
  if (this->File)
  {
    if (std::fflush(this->File) != 0 && !this->Errno)
    {
      this->Errno = errno ? errno : EIO;
    }
    if (std::fclose(this->File) != 0 && !this->Errno)
    {
      this->Errno = errno ? errno : EIO;
    }
    this->File = nullptr;
  }
  if (this->Errno)
  {
    error = "writing '" + this->Path + "' failed: " + std::strerror(this->Errno);
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
int vtkTetMeshWriterMesh::PairOf(std::size_t f) const
{
  const std::pair<int, int> pair(this->Materials[this->Interfaces[f].Tet], this->Across[f]);
  return static_cast<int>(std::lower_bound(this->Pairs.begin(), this->Pairs.end(), pair) - this->Pairs.begin());
}

int vtkTetMeshWriterMesh::RankOf(int label) const
{
  return static_cast<int>(std::lower_bound(this->Labels.begin(), this->Labels.end(), label) - this->Labels.begin());
}
