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
          std::vector<Tensor<1, dim>> g(quadrature.size() * n);
          std::vector<double>         w(quadrature.size());
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              w[q] = fe_values.JxW(q);
              for (unsigned int i = 0; i < n; ++i)
                g[q * n + i] = fe_values.shape_grad_component(i, q, fe.system_to_component_index(i).first);
            }
          gradients.push_back(std::move(g));
          weights.push_back(std::move(w));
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
    DoFTools::extract_constant_modes(dof_handler, ComponentMask(dim, true), constant_modes);
    std::set<types::global_dof_index> touched;
    for (const auto &dofs : cell_dofs)
      touched.insert(dofs.begin(), dofs.end());
    for (const auto g : dof_handler.locally_owned_dofs())
      if (!touched.count(g))
        untouched.push_back(g);
  }

  template <int dim>
  double
  MeshSmoother<dim>::smooth(VectorType &x, const unsigned int sweeps, const double tolerance)
  {
    const auto &       fe        = dof_handler.get_fe();
    const unsigned int n         = fe.n_dofs_per_cell();
    const unsigned int n_q       = weights.empty() ? 0 : weights[0].size();
    const auto &       partition = *x.get_partitioner();
    const IndexSet     owned     = dof_handler.locally_owned_dofs();
    MPI_Comm           comm      = dof_handler.get_communicator();

    // Dirichlet data: every dof that is not free keeps its value in x
    AffineConstraints<double> constraints(DoFTools::extract_locally_relevant_dofs(dof_handler));
    for (unsigned int l = 0; l < free_dof.size(); ++l)
      {
        const auto g = partition.local_to_global(l);
        if (!free_dof[l] && !hanging.is_constrained(g))
          {
            constraints.add_line(g);
            constraints.set_inhomogeneity(g, x.local_element(l));
          }
      }
    constraints.merge(hanging, AffineConstraints<double>::left_object_wins, true);
    constraints.close();

    TrilinosWrappers::MPI::Vector solution(owned, comm), rhs(owned, comm);
    for (const auto g : owned)
      solution[g] = x[g];
    double change = 0.;
    for (unsigned int sweep = 0; sweep < sweeps; ++sweep)
      {
        matrix = 0.;
        rhs    = 0.;
        FullMatrix<double> cell_matrix(n, n);
        Vector<double>     cell_rhs(n);
        for (unsigned int c = 0; c < cell_dofs.size(); ++c)
          {
            const auto &dofs = cell_dofs[c];
            // J = dx/dX at the cell centre (the mean over the Gauss points)
            Tensor<2, dim> J;
            double         volume = 0.;
            for (unsigned int q = 0; q < n_q; ++q)
              {
                volume += weights[c][q];
                for (unsigned int i = 0; i < n; ++i)
                  {
                    const unsigned int d = fe.system_to_component_index(i).first;
                    for (unsigned int b = 0; b < dim; ++b)
                      J[d][b] += weights[c][q] * x[dofs[i]] * gradients[c][q * n + i][b];
                  }
              }
            J /= volume;
            // frozen Winslow coefficients: det(J)^2 J^{-1} J^{-T} (in 2D the
            // classical [[gamma, -beta], [-beta, alpha]])
            const double det = determinant(J);
            if (!(det > 0.))
              continue; // an inverted cell is left to the remap's own check
            const Tensor<2, dim> Jinv = invert(J);
            const Tensor<2, dim> K    = det * det * Jinv * transpose(Jinv);
            cell_matrix               = 0.;
            cell_rhs                  = 0.;
            for (unsigned int q = 0; q < n_q; ++q)
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  if (fe.system_to_component_index(i).first == fe.system_to_component_index(j).first)
                    cell_matrix(i, j) +=
                      weights[c][q] * (gradients[c][q * n + i] * (K * gradients[c][q * n + j]));
            constraints.distribute_local_to_global(cell_matrix, cell_rhs, dofs, matrix, rhs);
          }
        matrix.compress(VectorOperation::add);
        rhs.compress(VectorOperation::add);
        // rows of dofs in no assembled cell: keep their value
        for (const auto g : untouched)
          {
            matrix.set(g, g, 1.);
            rhs[g] = x[g];
          }
        matrix.compress(VectorOperation::insert);
        rhs.compress(VectorOperation::insert);

        // the metric changes little from step to step: the AMG hierarchy
        // is rebuilt every `rebuild_interval` solves only
        if (solves_since_rebuild++ % rebuild_interval == 0)
          {
            TrilinosWrappers::PreconditionAMG::AdditionalData data;
            data.elliptic       = true;
            data.constant_modes = constant_modes;
            amg.initialize(matrix, data);
          }
        TrilinosWrappers::MPI::Vector previous = solution;
        SolverControl control(200, tolerance * std::max(rhs.l2_norm(), 1e-300));
        SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
        cg.solve(matrix, solution, rhs, amg);
        constraints.distribute(solution);

        change = 0.;
        for (const auto g : owned)
          change = std::max(change, std::abs(solution[g] - previous[g]));
        change = Utilities::MPI::max(change, comm);
        for (const auto g : owned)
          x[g] = solution[g];
        x.update_ghost_values();
      }
    return change;
  }

  template class MeshSmoother<2>;
  template class MeshSmoother<3>;
} // namespace shism
