// Private to CrystalMesh::Filters: thread set-up shared by every stage.
#ifndef vtkCrystalMeshSMP_h
#define vtkCrystalMeshSMP_h

namespace crystalmesh
{
/**
 * ParaView's VTK starts on the Sequential SMP backend; switch to STDThread
 * once (unless VTK_SMP_BACKEND_IN_USE names a backend) so both cores work in
 * the GUI, pvpython and the CLI alike.
 */
void UseAllCores();

/** Limit both vtkSMPTools and OpenVDB's TBB to `threads` (0 = all cores). */
void SetThreadCount(int threads);
}

#endif
