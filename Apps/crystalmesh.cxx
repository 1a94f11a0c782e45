// SPDX-License-Identifier: BSD-3-Clause
// crystalmesh: the command-line front end of the CrystalMesh pipeline
// (MeshProgram.cxx; crystalmesh --help).
#include "MeshProgram.h"

int main(int argc, char* argv[])
{
  return crystalmesh::cli::MeshProgram(argc, argv, nullptr);
}
