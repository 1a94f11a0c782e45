// SPDX-License-Identifier: BSD-3-Clause
// crystalmesh-mpi: crystalmesh under MPI, with the same arguments; each
// process writes its piece of OUTPUT.pvtu (Documentation/parallel.md).
//
//   mpirun -np N crystalmesh-mpi INPUT -o OUTPUT.pvtu [options]
#include "CommandLine.h"
#include "MeshProgram.h"

#include "vtkMPI.h"
#include "vtkMPIController.h"
#include "vtkNew.h"

#include <chrono>
#include <iostream>
#include <thread>

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  const int rank = controller->GetLocalProcessId();
  if (rank > 0)
  {
    std::cout.setstate(std::ios::failbit); // --help once, from rank 0
  }
  // A failure ends the whole job at once: no process waits for one that has
  // gone. Every process runs the same steps, so most failures happen on all
  // of them: the others wait a second, so that rank 0 prints the message
  // once and its abort ends them; a failure of one process alone (its piece,
  // its memory) is printed by it, naming its rank.
  crystalmesh::cli::SetEnding(
    [rank](const std::string& line) {
      if (rank > 0)
      {
        std::this_thread::sleep_for(std::chrono::seconds(1));
      }
      std::cerr << (rank > 0 ? "[rank " + std::to_string(rank) + "] " : "") << line << std::endl;
    },
    [&controller](int code) {
      if (code == 0)
      {
        controller->Finalize();
        std::exit(0);
      }
      MPI_Abort(MPI_COMM_WORLD, code);
      std::exit(code);
    });
  const int code = crystalmesh::cli::MeshProgram(argc, argv, controller);
  vtkMultiProcessController::SetGlobalController(nullptr);
  controller->Finalize();
  return code;
}
