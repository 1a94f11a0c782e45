// SPDX-License-Identifier: BSD-3-Clause
// The crystalmesh program, run by its two mains: crystalmesh (one process)
// and crystalmesh-mpi (one of several MPI processes, each writing its piece).
#ifndef CrystalMeshMeshProgram_h
#define CrystalMeshMeshProgram_h

class vtkMultiProcessController;

namespace crystalmesh
{
namespace cli
{
/**
 * Parse argv, make the level set, mesh and write; returns the exit code
 * (failures end the program through Fail()). Without a controller it writes
 * one file in any of the formats; with one, the process writes its piece of
 * a .pvtu of as many pieces as the controller has processes.
 */
int MeshProgram(int argc, char* argv[], vtkMultiProcessController* controller);
}
}

#endif
