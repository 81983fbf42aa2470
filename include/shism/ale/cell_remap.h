#pragma once

#include <shism/ale/region_moments.h>
#include <shism/ale/remap_topology.h>

#include <array>
#include <utility>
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

    /// The same for a body with void whose material is in the cells of
    /// volume fraction phi > 0: the geometry only where the remap can reach,
    /// those cells and one layer of vertex neighbours around them (the
    /// material's reach in one remap, the fits' stencils), and the faces of
    /// these cells. The other cells and faces keep zero moments; a SHISM
    /// target is mostly void, far from its material. Only
    /// remap_volume_fraction() and what follows it may then be asked for.
    void
    set_motion(const double *x_old, const double *x_new, const std::vector<double> &phi);

    /// New cell averages of a field given by its old cell averages per unit
    /// volume (a density: mass, momentum or energy per volume), such that
    /// sum(average * V) changes only by what crosses the boundary.
    void
    remap_density(const std::vector<double> &old_average,
                  std::vector<double> &      new_average,
                  Reconstruction             reconstruction) const;

    /// Remap the mass of a body without void: the new densities, and the
    /// mass fluxes that remap_specific() then uses.
    void
    remap_mass(const std::vector<double> &density,
               std::vector<double> &      density_new,
               Reconstruction             reconstruction);

    /**
     * Remap the material volume of a body with void: the new volume
     * fractions phi (material volume over cell volume), and the material
     * volume fluxes that remap_material_mass() then uses. A face whose donor
     * is full passes its whole swept volume, one whose donor is void passes
     * nothing; from a mixed donor the flux is the donor-acceptor one of
     * Hirt & Nichols (J. Comput. Phys. 39, 1981, eq. 10): the acceptor's
     * fraction where the interface (the gradient of phi) faces the flux
     * (|n . n_f| >= cos 45 deg), the donor's otherwise, bounded so that the donor passes no more material than it
     * has and no more void than it has (each face getting the share of the
     * donor in proportion to its swept volume). Hence 0 <= phi <= 1 and
     * interfaces moving normal to themselves stay one cell wide.
     */
    void
    remap_volume_fraction(const std::vector<double> &phi, std::vector<double> &phi_new);

    /// After remap_volume_fraction(): the gradient of the old volume
    /// fraction in each interface cell (phi beyond pure_fraction from 0
    /// and 1), fitted on the old mesh; zero in the other cells. Its
    /// direction is the interface's normal (the donor-acceptor test above,
    /// and ALE/Mixed-cell stress).
    const std::vector<dealii::Tensor<1, dim>> &
    volume_fraction_gradient() const
    {
      return interface_gradient;
    }

    /// After remap_volume_fraction(): each material volume flux carries the
    /// donor's material density (reconstructed at the swept region's
    /// centroid); returns the new cell masses, and the mass fluxes become
    /// the carrier of remap_specific().
    void
    remap_material_mass(const std::vector<double> &material_density,
                        std::vector<double> &      mass_new,
                        Reconstruction             reconstruction);

    /// New cell values of a specific (per-mass) field q carried by the mass
    /// of the last remap_mass() or remap_material_mass(): each mass flux
    /// carries q reconstructed at its swept region's centroid, so
    /// sum(rho V q) is conserved and a uniform q stays uniform. Cells
    /// without material (void) take no part in the reconstruction, and keep
    /// their q while they stay empty. q_new is written on carried_cells()
    /// only (and sized to the cells): the other cells are void before and
    /// after, where q is the caller's.
    void
    remap_specific(const std::vector<double> &q,
                   std::vector<double> &      q_new,
                   Reconstruction             reconstruction) const;

    /// The same for n_fields fields at once, interleaved: field k of cell c
    /// at q[c * n_fields + k] (read and written on carried_cells() only).
    /// Each field's new values are those remap_specific() gives it alone,
    /// to the bit, and `outflow` holds each field's outflow(); the fits
    /// share each neighbour's offset and the fluxes each swept region's
    /// centroid, and the mesh is walked once for all (about fifteen fields
    /// are carried per remap).
    void
    remap_specific(const std::vector<double> &q,
                   unsigned int               n_fields,
                   std::vector<double> &      q_new,
                   Reconstruction             reconstruction,
                   std::vector<double> &      outflow) const;

    /// The cells remap_specific() reads q at and writes q_new at (those
    /// holding carrier before or after the remap, or touched by its fluxes).
    /// A SHISM target is mostly void: its fields are gathered and scattered
    /// over these only.
    const std::vector<unsigned int> &
    carried_cells() const
    {
      return carried;
    }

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

    /// max over cells |V_new - V_old - sum of swept volumes| / V_old (after
    /// the whole mesh's set_motion())
    double
    geometric_conservation_residual() const;

    /// What left through the boundary in the last remap: the amount of the
    /// density (remap_density, remap_mass), the material volume
    /// (remap_volume_fraction), the mass (remap_material_mass), or mass
    /// times q (remap_specific).
    double
    outflow() const
    {
      return last_outflow;
    }

    /// The part of outflow() through the boundaries `ids` (set once; a
    /// SHISM target's contact surface, where outflow is overlap with the
    /// penetrator).
    void
    book_separately(const std::vector<unsigned int> &ids)
    {
      separate_ids = ids;
    }
    double
    outflow_through_separate() const
    {
      return last_separate_outflow;
    }

    /// remap_volume_fraction() closes a void below 1e-6 of a cell (the
    /// fluxes' voids inside a body). With `keep`, a cell's void that came
    /// in through the boundary in this remap (a face whose donor is outside
    /// the mesh: a SHISM target's contact surface put back on the rod, away
    /// from a separating wall) is kept however small; closed, a wall that
    /// separates by less than 1e-6 of a cell per remap never opens.
    void
    keep_void_from_boundary(const bool keep)
    {
      keep_boundary_void = keep;
    }

  private:
    /// a volume fraction within this of 0 or 1 is pure
    static constexpr double pure_fraction = 1e-12;
    /// keep_void_from_boundary()
    bool keep_boundary_void = false;

    /// The moments of the reached cells and of the reached faces' swept
    /// regions, the cells' old vertices and centroids; resets the fits'
    /// geometry.
    void
    set_geometry(const double *x_old, const double *x_new);

    /// The least-squares geometry of cell c (its neighbours' offsets and
    /// the matrix's inverse), once per motion.
    void
    prepare_fit(unsigned int c) const;
    /// Least-squares gradients (limited: Barth-Jespersen) into `grad` for
    /// the cells `fitted` only (the others are left as they are), and each
    /// one's range into fit_range. `masked` (the carried fields, fitted on
    /// the cells holding carrier): from the neighbours holding it, since
    /// void holds no value and no flux leaves it.
    /// With n_fields interleaved fields (field k of cell c at
    /// average[c * n_fields + k]), the gradient and the range of each at
    /// [c * n_fields + k].
    void
    fit_gradients(const std::vector<double> &          average,
                  unsigned int                         n_fields,
                  bool                                 limited,
                  bool                                 masked,
                  const std::vector<unsigned int> &    fitted,
                  std::vector<dealii::Tensor<1, dim>> &grad) const;

    /// Per cell the new amounts of carrier times each of the n_fields
    /// interleaved fields of q, reconstructed at each swept region's
    /// centroid; per field what left through the boundary, and through the
    /// separate boundaries. The first field's face fluxes are kept in
    /// carried_flux (the next carrier's, after remap_material_mass()).
    void
    carry(const std::vector<double> &q,
          unsigned int               n_fields,
          Reconstruction             reconstruction,
          std::vector<double> &      amount_new,
          std::vector<double> &      outflow,
          std::vector<double> &      separate_outflow) const;

    /// Per face, the integral of the donor's reconstruction of the density
    /// u over the swept region (into cells[0] when positive).
    std::vector<double>
    face_fluxes(const std::vector<double> &u, Reconstruction reconstruction) const;

    /// Add each face's flux to the cell it points into and take it from
    /// the other (outflow where that is outside); sets outflow().
    void
    add_face_fluxes(const std::vector<double> &flux, std::vector<double> &amount) const;
    /// The same over the listed faces only (the others carry nothing).
    void
    add_face_fluxes(const std::vector<double> &      flux,
                    const std::vector<unsigned int> &faces,
                    std::vector<double> &            amount) const;
    /// One face's flux of field k of n_fields interleaved ones: added to
    /// the cell the face points into, taken from the other, or subtracted
    /// from `outflow` where that is outside (and from `separate_outflow`
    /// through the separate boundaries).
    void
    add_face_flux(unsigned int         f,
                  double               flux,
                  unsigned int         n_fields,
                  unsigned int         k,
                  std::vector<double> &amount,
                  double &             outflow,
                  double &             separate_outflow) const;

    /// After the carrier changed: the faces it flows through (with a
    /// donor inside) and the cells that hold it, which are all that the
    /// carried fields' fluxes and gradients visit.
    void
    index_carrier();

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
    /// 0, 1, ..., n_faces - 1
    std::vector<unsigned int>       every_face;
    std::vector<RegionMoments<dim>> cell_old, cell_new, swept;
    /// the cells and faces whose geometry the last motion set up (all, or
    /// the region its material reaches)
    bool                      whole_mesh = true;
    std::vector<unsigned int> reached_cells, reached_faces;
    /// unit normal of each face at its old position
    std::vector<dealii::Tensor<1, dim>> face_normal;
    /// the geometry of the gradients: per cell its vertex neighbours in one
    /// flat array (from neighbour_start[c] to neighbour_start[c + 1]; fixed
    /// with the topology), the old centroids and vertices (set_motion), and
    /// for the cells fitted since (prepare_fit) the neighbours' centroid
    /// offsets from the cell's and the inverse of the least-squares matrix
    std::vector<unsigned int>                              neighbour_start;
    std::vector<unsigned int>                              neighbour;
    std::vector<dealii::Point<dim>>                        centroid_old;
    std::vector<std::array<dealii::Point<dim>, 1u << dim>> vertex_old;
    mutable std::vector<dealii::Tensor<1, dim>>            neighbour_offset;
    mutable std::vector<dealii::Tensor<2, dim>>            least_squares_inverse;
    mutable std::vector<char>                              fit_prepared;
    mutable double            last_outflow = 0., last_separate_outflow = 0.;
    std::vector<unsigned int> separate_ids;
    /// what the specific fields go with (the mass of the last remap_mass()
    /// or remap_material_mass(); the material volume in between): per face
    /// its flux, per cell its old and new amount
    std::vector<double> carrier_flux, carrier_old, carrier_new;
    std::vector<unsigned int> carrier_faces, carrier_cells;
    /// carried_cells()
    std::vector<unsigned int> carried;
    /// carry()'s work space, read only where it was written for the
    /// fields carried: the fields' gradients (on the carrier's cells) and
    /// remap_specific()'s amounts (on the carried cells); and the first
    /// field's face fluxes, zero off carrier_faces (index_carrier() clears
    /// what the last carrier used). The fields are carried over a mesh that
    /// is mostly void: clearing whole arrays for each was 7 % of a SHISM
    /// run.
    mutable std::vector<dealii::Tensor<1, dim>> carried_gradient;
    mutable std::vector<double>                 carried_flux, carried_amount;
    /// the interface cells' gradients of phi (remap_volume_fraction)
    std::vector<dealii::Tensor<1, dim>> interface_gradient;
    /// per cell (and field) fitted by fit_gradients(): the range of its
    /// value and its (unmasked) neighbours', which bounds its
    /// reconstruction
    mutable std::vector<std::array<double, 2>> fit_range;
    /// the specks of material (remap_volume_fraction), each with the
    /// neighbour it is handed to
    std::vector<std::pair<unsigned int, unsigned int>> specks;
    /// per cell: held void before the remap (remap_volume_fraction)
    std::vector<char> mixed;
  };
} // namespace shism
