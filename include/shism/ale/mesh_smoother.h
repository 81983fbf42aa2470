#pragma once

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <vector>

namespace shism
{
  /**
   * Equipotential (Winslow) smoothing of the nodes of a transition band,
   * with the reference mesh as the logical space: the band's nodes are
   * placed so that the reference coordinates X are harmonic functions of
   * the physical ones, g^{ij} d^2 x / dX_i dX_j = 0 with the contravariant
   * metric g = J^{-1} J^{-T}, J = dx/dX (Winslow, J. Comput. Phys. 1, 1967;
   * Knupp & Steinberg, "Fundamentals of Grid Generation", 1993, ch. 8).
   * Every node outside the band is Dirichlet data (Lagrangian, prescribed
   * or Eulerian positions).
   *
   * Fixed point with frozen coefficients: the metric of each cell is taken
   * at its centre from the current iterate, the equation is discretized in
   * divergence form with Q1 elements on the reference mesh (2^dim Gauss
   * points; the geometry of the reference cells is cached at set-up) and
   * solved by CG with Trilinos ML AMG, warm-started from the previous
   * iterate. Why a fixed point and not KINSOL: each frozen system is a
   * symmetric positive definite Laplacian-like problem that AMG solves in a
   * few iterations, the Newton Jacobian of the full Winslow operator is not
   * symmetric and would need GMRES, and two or three fixed-point sweeps
   * already move the band to within a small fraction of a cell of the
   * converged positions, which is all a remap needs (the warm start from
   * the previous step does the rest).
   */
  template <int dim>
  class MeshSmoother
  {
  public:
    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /// `free_dof[i]` (per locally relevant dof of the Q1^dim position
    /// field) marks the band's unknowns; `hanging` are the mesh's
    /// hanging-node constraints.
    MeshSmoother(const dealii::DoFHandler<dim> &                                  dof_handler,
                 const dealii::AffineConstraints<double> &                        hanging,
                 std::shared_ptr<const dealii::Utilities::MPI::Partitioner> partitioner,
                 const std::vector<char> &                                        free_dof);

    /// On entry `x` holds the Dirichlet positions of the fixed dofs and a
    /// first guess for the free ones; on exit the smoothed positions.
    /// Returns the largest change of a free node in the last sweep.
    double
    smooth(VectorType &x, unsigned int sweeps, double tolerance);

  private:
    const dealii::DoFHandler<dim> &          dof_handler;
    const dealii::AffineConstraints<double> &hanging;
    std::shared_ptr<const dealii::Utilities::MPI::Partitioner> partitioner;
    std::vector<char>                        free_dof;
    /// owned dofs in no cell with an unknown (identity rows)
    std::vector<dealii::types::global_dof_index> untouched;
    /// per locally owned cell with an unknown: its dofs, and at each Gauss point the
    /// reference gradients of the shape functions and the weight
    std::vector<std::vector<dealii::types::global_dof_index>> cell_dofs;
    std::vector<std::vector<dealii::Tensor<1, dim>>>          gradients; // [cell][q * n + k]
    std::vector<std::vector<double>>                          weights;   // [cell][q]
    dealii::TrilinosWrappers::SparseMatrix                    matrix;
    std::vector<std::vector<bool>>                            constant_modes;
    dealii::TrilinosWrappers::PreconditionAMG                 amg;
    unsigned int                                              solves_since_rebuild = 0;
    static constexpr unsigned int                             rebuild_interval     = 50;
  };
} // namespace shism
