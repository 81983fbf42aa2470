#pragma once

#include <shism/ale/region_moments.h>
#include <shism/ale/remap_topology.h>

#include <vector>

namespace shism
{
  /**
   * Conservative remap of cell averages from one Q1 mesh to another with
   * the same connectivity (an ALE mesh motion), in flux form: each face's
   * swept region (the region between its old and its new position) carries
   * the donor cell's reconstruction across. The swept regions' volumes and
   * first moments are exact (planar polygons, volumes of revolution,
   * trilinear hexahedra), and the lateral sides of neighbouring swept
   * regions coincide, so V_new = V_old + sum of swept volumes holds to
   * round-off (the geometric conservation law) and a uniform state stays
   * uniform. Second order by a piecewise-linear reconstruction (least
   * squares over the vertex neighbours, exact for linear fields) with the
   * Barth-Jespersen limiter: the reconstruction at the cell's vertices
   * stays within the range of the cell and its vertex neighbours, so there
   * are no new extrema while the faces move less than a cell, and linear
   * fields are left alone away from the boundary.
   */
  template <int dim>
  class CellRemap
  {
  public:
    enum class Reconstruction
    {
      first_order,
      linear,
      limited_linear
    };

    CellRemap(const RemapTopology<dim> &topology, bool axisymmetric);

    /// The geometry of the motion from the node positions x_old to x_new
    /// (flat, by local dof; hanging nodes on their coarse faces).
    void
    set_motion(const double *x_old, const double *x_new);

    /// New cell averages of a field given by its old cell averages per unit
    /// volume (a density: mass, momentum or energy per volume), such that
    /// sum(average * V) changes only by what crosses the boundary.
    void
    remap_density(const std::vector<double> &old_average,
                  std::vector<double> &      new_average,
                  Reconstruction             reconstruction) const;

    /// Remap the mass: the new densities, and the mass fluxes that
    /// remap_specific() then uses.
    void
    remap_mass(const std::vector<double> &density,
               std::vector<double> &      density_new,
               Reconstruction             reconstruction);

    /// New cell values of a specific (per-mass) field q carried by the mass
    /// of the last remap_mass(): each mass flux carries q reconstructed at
    /// its swept region's centroid, so sum(rho V q) is conserved and a
    /// uniform q stays uniform.
    void
    remap_specific(const std::vector<double> &q,
                   std::vector<double> &      q_new,
                   Reconstruction             reconstruction) const;

    const std::vector<RegionMoments<dim>> &
    old_cells() const
    {
      return cell_old;
    }

    const std::vector<RegionMoments<dim>> &
    new_cells() const
    {
      return cell_new;
    }

    /// max over cells |V_new - V_old - sum of swept volumes| / V_old
    double
    geometric_conservation_residual() const;

    /// What left through the boundary in the last remap_density() or
    /// remap_mass() (the amount of the density), or remap_specific() (the
    /// amount of mass times q).
    double
    outflow() const
    {
      return last_outflow;
    }

  private:
    std::vector<dealii::Tensor<1, dim>>
    gradients(const std::vector<double> &average, bool limited) const;

    /// Per face, the integral of the donor's reconstruction of the density
    /// u over the swept region (into cells[0] when positive).
    std::vector<double>
    face_fluxes(const std::vector<double> &u, Reconstruction reconstruction) const;

    /// The amounts (u V) of the density u before and after the remap;
    /// returns the face fluxes.
    std::vector<double>
    transport(const std::vector<double> &u,
              Reconstruction             reconstruction,
              std::vector<double> &      amount_old,
              std::vector<double> &      amount_new) const;

    /// The cell a face's swept region belonged to (-1: outside).
    int
    donor(const unsigned int f) const
    {
      return swept[f].volume > 0. ? topology.faces[f].cells[1] :
                                    topology.faces[f].cells[0];
    }

    const RemapTopology<dim> &      topology;
    const bool                      axisymmetric;
    std::vector<RegionMoments<dim>> cell_old, cell_new, swept;
    std::vector<dealii::Tensor<2, dim>> least_squares_inverse;
    /// old vertex positions of each cell (the limiter's evaluation points)
    std::vector<std::array<dealii::Point<dim>, 1u << dim>> cell_vertices;
    mutable double last_outflow = 0.;
    /// of the last remap_mass(): per face the mass flux, per cell the old
    /// and the new mass
    std::vector<double> mass_flux, mass_old, mass_new;
  };
} // namespace shism
