#include <deal.II/base/quadrature_lib.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>

#include <shism/ale/mesh_smoother.h>

#include <set>

namespace shism
{
  using namespace dealii;

  template <int dim>
  MeshSmoother<dim>::MeshSmoother(
    const DoFHandler<dim> &                                  dof_handler_,
    const AffineConstraints<double> &                        hanging_,
    const std::shared_ptr<const Utilities::MPI::Partitioner> partitioner_,
    const std::vector<char> &                                free_dof_)
    : dof_handler(dof_handler_)
    , hanging(hanging_)
    , partitioner(partitioner_)
    , free_dof(free_dof_)
  {
    const auto &       fe = dof_handler.get_fe();
    const QGauss<dim>  quadrature(2);
    FEValues<dim>      fe_values(fe, quadrature, update_gradients | update_JxW_values);
    const unsigned int n = fe.n_dofs_per_cell();
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          std::vector<types::global_dof_index> dofs(n);
          cell->get_dof_indices(dofs);
          // only cells with an unknown enter the system
          bool has_unknown = false;
          for (const auto g : dofs)
            has_unknown = has_unknown || free_dof[partitioner->global_to_local(g)];
          if (!has_unknown)
            continue;
          fe_values.reinit(cell); // the reference mesh: set-up only
          cell_dofs.push_back(dofs);
          FullMatrix<double> m(n, n);
          // the reference Laplacian of each component
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            for (unsigned int i = 0; i < n; ++i)
              for (unsigned int j = 0; j < n; ++j)
                if (fe.system_to_component_index(i).first == fe.system_to_component_index(j).first)
                  m(i, j) += fe_values.JxW(q) *
                             (fe_values.shape_grad_component(i, q, fe.system_to_component_index(i).first) *
                              fe_values.shape_grad_component(j, q, fe.system_to_component_index(j).first));
          cell_matrices.push_back(std::move(m));
        }
    // the pattern of the (component-wise) Laplacian, with every dof that is
    // not free constrained
    const IndexSet relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);
    AffineConstraints<double> pattern_constraints(relevant);
    pattern_constraints.merge(hanging, AffineConstraints<double>::left_object_wins, true);
    DynamicSparsityPattern dsp(relevant);
    DoFTools::make_sparsity_pattern(dof_handler, dsp, pattern_constraints, false);
    matrix.reinit(dof_handler.locally_owned_dofs(),
                  dof_handler.locally_owned_dofs(),
                  dsp,
                  dof_handler.get_communicator());
    // every dof that is not free has no correction; hanging dofs follow
    // their masters
    constraints.reinit(relevant);
    for (const auto g : relevant)
      if (!free_dof[partitioner->global_to_local(g)] && !hanging.is_constrained(g))
        constraints.add_line(g);
    constraints.merge(hanging, AffineConstraints<double>::left_object_wins, true);
    constraints.close();
    for (unsigned int c = 0; c < cell_dofs.size(); ++c)
      constraints.distribute_local_to_global(cell_matrices[c], cell_dofs[c], matrix);
    matrix.compress(VectorOperation::add);
    // rows of dofs in no assembled cell: identity
    std::set<types::global_dof_index> touched;
    for (const auto &dofs : cell_dofs)
      touched.insert(dofs.begin(), dofs.end());
    for (const auto g : dof_handler.locally_owned_dofs())
      if (!touched.count(g))
        matrix.set(g, g, 1.);
    matrix.compress(VectorOperation::insert);
    std::vector<std::vector<bool>> constant_modes;
    DoFTools::extract_constant_modes(dof_handler, ComponentMask(dim, true), constant_modes);
    TrilinosWrappers::PreconditionAMG::AdditionalData data;
    data.elliptic       = true;
    data.constant_modes = constant_modes;
    amg.initialize(matrix, data);
  }

  template <int dim>
  double
  MeshSmoother<dim>::smooth(VectorType &x, const double tolerance)
  {
    const IndexSet owned = dof_handler.locally_owned_dofs();
    MPI_Comm       comm  = dof_handler.get_communicator();
    // the correction dx of the free dofs: A dx = -A x, dx = 0 on the dofs
    // that are not free (x holds their positions)
    TrilinosWrappers::MPI::Vector correction(owned, comm), rhs(owned, comm);
    const unsigned int            n = dof_handler.get_fe().n_dofs_per_cell();
    Vector<double>                cell_rhs(n);
    for (unsigned int c = 0; c < cell_dofs.size(); ++c)
      {
        const auto &dofs = cell_dofs[c];
        cell_rhs         = 0.;
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            cell_rhs(i) -= cell_matrices[c](i, j) * x[dofs[j]];
        constraints.distribute_local_to_global(cell_rhs, dofs, rhs);
      }
    rhs.compress(VectorOperation::add);
    ReductionControl control(200, 1e-300, tolerance);
    SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
    cg.solve(matrix, correction, rhs, amg);
    constraints.distribute(correction);
    double change = 0.;
    for (const auto g : owned)
      {
        change = std::max(change, std::abs(correction[g]));
        x[g] += correction[g];
      }
    x.update_ghost_values();
    return Utilities::MPI::max(change, comm);
  }

  template class MeshSmoother<2>;
  template class MeshSmoother<3>;
} // namespace shism
