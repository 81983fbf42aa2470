#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/la_parallel_vector.h>

#include <shism/ale/cell_remap.h>
#include <shism/ale/material_region.h>
#include <shism/ale/mesh_smoother.h>
#include <shism/ale/mixed_cell_closure.h>
#include <shism/ale/remap_topology.h>
#include <shism/base/geometry.h>
#include <shism/contact/surface_extract.h>
#include <shism/lagrange/boundary_conditions.h>
#include <shism/lagrange/energy_ledger.h>
#include <shism/lagrange/q1_geometry.h>
#include <shism/material/cell_state.h>
#include <shism/material/material_model.h>
#include <shism/mesh/mesh_builder.h>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace shism
{
  using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

  /**
   * A Lagrangian solid body: Q1 nodal velocity and position
   * (FE_Q(1)^dim, lumped mass), one stress state per cell (one-point
   * integration, Flanagan-Belytschko viscous hourglass control), linear +
   * quadratic artificial bulk viscosity, explicit central-difference time
   * integration in velocity-Verlet (kick-drift-kick) form.
   *
   * After set-up everything the step needs is in flat arrays (cell -> local
   * dof indices, lumped masses, boundary lists, hanging-node constraints):
   * the step is tight loops over them and never touches FEValues.
   */
  template <int dim>
  class LagrangianBody
  {
  public:
    static constexpr unsigned int n_vertices = 1u << dim;

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Read the body's parameters from the current (body) subsection.
    LagrangianBody(const std::string &       name,
                   Geometry                  geometry,
                   dealii::ParameterHandler &prm,
                   const ParameterContext &  context,
                   MPI_Comm                  communicator);

    /// Build mesh, dofs, flat arrays and the initial state (t = 0).
    void
    setup(unsigned int extra_global_refinement);

    /// The body's stable time step at the current state (CFL applied by the
    /// caller), global over MPI ranks.
    double
    stable_time_step() const;

    /// First half of the step from t to t + dt: keep the state at t as the
    /// last good one, then the first half kick (velocity at t + dt/2).
    /// Contact corrects that velocity before end_step().
    void
    begin_step(double t, double dt, dealii::TimerOutput &timer);

    /// Second half: drift, kinematics, stress update, forces, second half
    /// kick. Throws SimulationFailure if a cell inverts or a value is not
    /// finite; the caller then restores the last good state of every body.
    void
    end_step(double t, double dt, dealii::TimerOutput &timer);

    /// Eulerian and ALE bodies, after every body's end_step() (the tracked
    /// body has then moved too): every `Remap interval` steps, move the mesh
    /// to its new positions and remap the state onto it.
    void
    remap(double t, dealii::TimerOutput &timer);

    /// Back to the state saved by the last begin_step().
    void
    restore_last_good();

    /// The boundary ids of the whole mesh (all ranks).
    std::set<dealii::types::boundary_id>
    boundary_ids() const;

    /// This rank's share of the boundary with the given ids (for contact),
    /// and of the faces that eroded cells have exposed.
    SurfaceExtract<dim>
    extract_surface(const std::set<dealii::types::boundary_id> &ids) const;

    const VectorType &
    current_position() const
    {
      return position;
    }

    const VectorType &
    current_velocity() const
    {
      return velocity;
    }

    /// The inverse lumped mass of an owned dof for contact: 0 where a
    /// boundary condition sets the velocity, -1 for a node without mass
    /// (in void).
    double
    contact_inverse_mass(const unsigned int local_dof) const
    {
      // a node without mass is void whatever its velocity conditions: a
      // void node on the axis must not anchor the contact axially
      if (!(inverse_mass[local_dof] > 0.))
        return -1.;
      return velocity_is_set[local_dof] ? 0. : inverse_mass[local_dof];
    }

    /// The velocity of the previous step's drift, v^{n-1/2}.
    const VectorType &
    previous_drift_velocity() const
    {
      return drift_velocity;
    }

    /// Add contact velocity increments `dv` to the owned dofs `local_dofs`
    /// (between the kicks) and book the contact work. Collective (ghost
    /// update).
    ///
    /// The impulse J = m dv acts like a force J / dt of the leapfrog step
    /// v^{n+1/2} = v^{n-1/2} + dt (f^n + J / dt) / m, so its work is
    /// J (v^{n-1/2} + v^{n+1/2}) / 2 (zero while two surfaces move
    /// together) and the work of f^n is booked with the corrected v^{n+1/2}
    /// (end_step), which keeps the compatible energy update exact.
    void
    apply_contact_velocity_change(const std::vector<unsigned int> &local_dofs,
                                  const std::vector<double> &      dv);

    /// Global energies, momentum, ... now.
    EnergyLedger
    ledger() const;

    /// What is not finite on this rank (a total of the ledger, or the first
    /// cell with a non-finite mass, energy, density or stress, with where it
    /// is), for the diagnostic of a run whose energy balance became NaN;
    /// empty if all is finite.
    std::string
    non_finite_report() const;

    /// Write the fields; returns the written record file (pvtu) name.
    std::string
    write_output(const std::string &directory,
                 unsigned int       counter,
                 double             time,
                 const std::string &tag = "") const;

    /// Error of a nodal ("velocity", "displacement") or cell ("stress")
    /// field against `exact` in norm "L1", "L2" or "Linfty" at time t;
    /// relative to the norm of the exact field if `relative`; `region` is
    /// the weight function (expression in x, y[, z]) of the norm.
    double
    compute_error(const std::string &    field,
                  dealii::Function<dim> &exact,
                  const std::string &          norm,
                  bool                         relative,
                  const std::string &          region,
                  double                       time) const;

    const std::string &
    name() const
    {
      return body_name;
    }

    dealii::types::global_cell_index
    n_global_cells() const
    {
      return triangulation.n_global_active_cells();
    }

    double
    minimal_cell_diameter() const;

    /// The largest reference x (current x for an Eulerian body: the lab
    /// frame) at which the x velocity crosses `threshold` (interpolated
    /// along the cells' x edges); -infinity if nowhere. Tracks a wave front
    /// running in +x.
    double
    velocity_front(double threshold) const;

    /// Failed cells (a material history variable "failed" != 0): a line
    /// with their number, the range of their reference x and the earliest
    /// failure time; empty if the material keeps no failure state.
    std::string
    failure_summary() const;

    /// "largest plastic strain of <body> = ..." over the cells with
    /// material, or "" if the material has no plastic strain.
    std::string
    plastic_strain_summary() const;

    /// The summary line of the erosion ("" if off): eroded cells, their
    /// mass.
    std::string
    erosion_summary() const;

    /// The number of cells eroded so far: the body's surface (for contact,
    /// and a SHISM penetrator's partners) changes whenever it grows.
    unsigned int
    n_eroded_cells() const
    {
      return n_eroded;
    }

    /// Erosion on (Numerics/Erosion strain > 0)?
    bool
    erodes() const
    {
      return erosion_strain > 0.;
    }

    /// Bounding box of the current configuration: (min, max) per direction.
    std::array<std::pair<double, double>, dim>
    current_extent() const;

    double
    maximal_reference_cell_diameter() const;

    /// For an ALE body with void: a line with the material's volume and
    /// centroid, the number of mixed cells, the range of the volume
    /// fractions and of the velocity of the nodes that carry mass; empty
    /// otherwise.
    std::string
    material_summary() const;

    /// The mesh is remapped (Mesh motion eulerian or ale).
    bool
    remapped() const
    {
      return eulerian;
    }

    /// Mesh motion = ale: the largest distance of a smoothed band node from
    /// its Eulerian position (reference + tracking offset) over the run, m;
    /// negative without a band.
    double
    largest_band_departure() const
    {
      return smoothed_band ? dealii::Utilities::MPI::max(band_departure, communicator) : -1.;
    }

    /// Mesh motion = ale: the number of remaps whose target folded a cell
    /// and went only part of the way (relax_folded_target()).
    unsigned int
    n_relaxed_remaps() const
    {
      return dealii::Utilities::MPI::max(relaxed_remaps, communicator);
    }

    /// Mesh motion = ale: the number of remaps whose target folded a cell
    /// and whose band's nodes untangled it (untangle_band()).
    unsigned int
    n_untangled_remaps() const
    {
      return dealii::Utilities::MPI::max(untangled_remaps, communicator);
    }

    /// Tracking = centre of mass: the name of the body followed; empty for
    /// prescribed tracking.
    const std::string &
    tracked_body_name() const
    {
      return tracked_body;
    }

    /// Follow the centre of mass of `body` (which may be this one) from its
    /// position now (call after set-up, before the first step).
    void
    track(const LagrangianBody<dim> &body);

    /// Centre of the nodal masses, m (global over MPI ranks).
    dealii::Point<dim>
    centre_of_mass() const;

    /// Displacement of the Eulerian mesh from its reference position at t.
    dealii::Tensor<1, dim>
    tracking_offset(double t) const;

    /// The reference positions of the prescribed nodes (the vertices of the
    /// 'Prescribed boundary ids' that do not hang), in the order in which
    /// a prescribed node motion fills their positions; valid after set-up.
    const std::vector<dealii::Point<dim>> &
    prescribed_node_references() const
    {
      return prescribed_references;
    }

    /// Where the prescribed nodes go at time t: fills one position per
    /// prescribed_node_references() entry.
    using PrescribedNodeMotion =
      std::function<void(double t, std::vector<dealii::Point<dim>> &positions)>;

    /// Replace the 'Prescribed displacement' of the parameters by a module's
    /// motion (the SHISM contact surface: the partners on the penetrator).
    void
    set_prescribed_node_motion(PrescribedNodeMotion motion)
    {
      prescribed_motion = std::move(motion);
    }

    /// The coarse mesh of the generators 'shism penetrator' / 'shism
    /// target' (call before set-up).
    void
    set_coarse_mesh(std::function<void(dealii::Triangulation<dim> &)> builder)
    {
      coarse_mesh = std::move(builder);
    }

    /// The material fills the box [lower, upper], void the rest (a SHISM
    /// target's plate; call before set-up).
    void
    set_material_box(const dealii::Point<dim> &lower, const dealii::Point<dim> &upper)
    {
      material_region.set_box(lower, upper);
      has_void = true;
    }

    /// The initial velocity is this uniform vector instead of the
    /// parameters' 'Initial velocity' (the SHISM frames; call before
    /// set-up).
    void
    set_uniform_initial_velocity(const dealii::Tensor<1, dim> &v)
    {
      uniform_initial_velocity = v;
    }

    /// The velocity of the frame the body's fixed and symmetry conditions
    /// hold (zero unless set): a SHISM target in the reverse-ballistic
    /// frame moves at the striking velocity, its clamped rim with it.
    void
    set_frame_velocity(const dealii::Tensor<1, dim> &v)
    {
      frame_velocity = v;
    }

    /// Material mass the remap carried out through the prescribed
    /// boundaries (a SHISM target: overlap with the penetrator), kg; part
    /// of the outflow of ledger(). Collective.
    double
    prescribed_outflow() const
    {
      return dealii::Utilities::MPI::sum(prescribed_outflow_mass, communicator);
    }

    /// 'Initial velocity' was set in the parameters (not zero).
    bool
    has_initial_velocity() const
    {
      return initial_velocity_is_set;
    }

    /// The material region was set in the parameters.
    bool
    has_material_region() const
    {
      return !material_region.fills_everything();
    }

    const std::vector<unsigned int> &
    prescribed_boundary_ids() const
    {
      return prescribed_ids;
    }

    /// Lines for the list of active modules.
    std::vector<std::string>
    module_descriptions() const;

  private:
    struct ConstrainedDof
    {
      unsigned int                                  dof;
      std::vector<std::pair<unsigned int, double>> masters;
    };

    struct PrescribedDof
    {
      unsigned int          dof;
      unsigned int          component;
      dealii::Point<dim>    reference_position;
    };

    struct PressureFace
    {
      unsigned int cell;
      unsigned int vertices[n_vertices / 2];
      dealii::Point<dim> reference_centre;
    };

    template <bool axisymmetric>
    void
    compute_geometry(const double (&x)[n_vertices][dim],
                     CellGeometry<dim> &g) const;

    void
    gather(unsigned int c, const VectorType &vec, double (&out)[n_vertices][dim]) const;

    /// The normals of the mixed cells' interfaces at the last remap (the
    /// gradients of phi) where the mixed-cell stress is traction-free;
    /// empty otherwise and before the first remap.
    const std::vector<Tensor<1, dim>> &
    interface_normals() const;

    /// The smallest scaled corner Jacobian of cell c with its nodes at x.
    double
    scaled_jacobian(unsigned int c, const VectorType &x) const;

    /// The vertex average of cell c at the current positions.
    dealii::Point<dim>
    cell_centre(unsigned int c) const;

    void
    kick(double h, double t_bc);
    void
    book_contact_velocity_change();
    /// Book the corner-force work over a kick of length h done with the
    /// mean of two nodal velocity fields in the cells' energies.
    void
    book_corner_work(double h, const VectorType &v_before, const VectorType &v_after);
    void
    drift(double dt);
    void
    distribute_constraints(VectorType &vec) const;
    void
    condense_and_compress(VectorType &vec) const;

    template <bool axisymmetric>
    void
    compute_kinematics(double dt);
    /// The corner forces and the time step; at the positions of the last
    /// compute_kinematics() (`at_kinematics_positions`) from the geometry
    /// it kept.
    template <bool axisymmetric>
    void
    compute_forces(double t, bool at_kinematics_positions);
    void
    apply_pressure(double t);
    void
    update_artificial_viscosity(double dt);

    /// Eulerian mesh motion: move the nodes back to their reference
    /// positions and remap the state onto them (lagrangian_body_remap.cc).
    void
    remap_to_reference(double t);
    /// A target mesh of the remap that folds a cell: its nodes go part of
    /// the way (lagrangian_body_remap.cc).
    void
    relax_folded_target(VectorType &target);
    /// The band's nodes of the cells that `folds` names move to untangle
    /// them (lagrangian_body_remap.cc).
    void
    untangle_band(VectorType &                                                 target,
                  const std::function<bool(unsigned int, const VectorType &)> &folds);
    /// Remap of mass and volume fractions of a body with void.
    void
    remap_material(std::vector<double> &new_mass, std::vector<double> &density_new);
    /// Nodes without mass (in void) take the mean velocity of the massive
    /// nodes of their cells (none: they keep theirs), so that the void next
    /// to material moves with it in the Lagrangian step.
    void
    extend_velocity_into_void();
    /// ale mesh motion: the node classes (Lagrangian, band, Eulerian) and
    /// the smoother of the band.
    void
    setup_smoothing_band();
    /// Where the Eulerian nodes are at time t: reference positions plus the
    /// tracking displacement.
    void
    eulerian_positions(double t, VectorType &target) const;

    /// Erosion (Numerics/Erosion strain), after the step's second kick:
    /// cells whose plastic strain has reached the limit leave the body with
    /// their mass, momentum and energy booked out; then the forces without
    /// them (lagrangian_body_erosion.cc).
    void
    erode();
    /// The erosion's checks of the parameters (at construction) and its
    /// set-up checks and tables.
    void
    check_erosion() const;
    void
    setup_erosion();
    /// Has `cell` (owned; one rank) eroded? Is face f of it an interior
    /// face that erosion has exposed (its neighbour eroded)?
    bool
    is_eroded(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell) const;
    bool
    exposed_by_erosion(const typename dealii::DoFHandler<dim>::active_cell_iterator &cell,
                       unsigned int                                               f) const;
    /// Cells at the spikes of the surface (interior angle below the
    /// erosion angle), live ones only, in 2D.
    std::vector<unsigned int>
    cells_at_spikes() const;
    /// Live cells that the eroded ones cut off from the body: those not
    /// joined by faces of live cells to its heaviest part.
    std::vector<unsigned int>
    cells_cut_off() const;

    void
    deposit_initial_energy();
    void
    save_state();
    void
    restore_state();

    void
    fail(const std::string &       quantity,
         const dealii::Point<dim> &where,
         const std::string &       detail) const;

    // parameters
    const std::string      body_name;
    const Geometry         geometry;
    const ParameterContext context;
    MPI_Comm               communicator;
    MeshBuilder            mesh_builder;
    BoundaryConditions<dim> boundary_conditions;
    std::unique_ptr<MaterialModel>             material;
    std::unique_ptr<dealii::FunctionParser<dim>> initial_velocity;
    bool                                         initial_velocity_is_set = false;
    std::optional<dealii::Tensor<1, dim>>        uniform_initial_velocity;
    dealii::Tensor<1, dim>                       frame_velocity;
    std::function<void(dealii::Triangulation<dim> &)> coarse_mesh;
    double linear_viscosity;
    double quadratic_viscosity;
    double hourglass_coefficient;
    double hourglass_stiffness;
    bool
    hourglass_control() const
    {
      return hourglass_coefficient > 0. || hourglass_stiffness > 0.;
    }
    double damping;
    bool   eulerian = false; ///< the mesh is remapped (eulerian or ale)
    bool   smoothed_band = false; ///< ale: Lagrangian nodes, a smoothed band
    std::vector<unsigned int> lagrangian_ids;
    std::vector<unsigned int> prescribed_ids;
    std::unique_ptr<dealii::FunctionParser<dim>> prescribed_displacement;
    /// the prescribed nodes: reference positions and local dofs
    std::vector<dealii::Point<dim>>                 prescribed_references;
    std::vector<std::array<unsigned int, dim>>      prescribed_node_dofs;
    /// the farthest a prescribed node moves in one remap beyond what its
    /// place moved since the last remap, m
    std::vector<double>                             prescribed_step_limit;
    /// where the last remap placed each prescribed node
    std::vector<dealii::Point<dim>>                 prescribed_last_placed;
    PrescribedNodeMotion                            prescribed_motion;
    double                    band_width       = 0.;
    /// the band reaches every interior node: no Eulerian far field is left
    /// (allowed, and said at start-up: the whole interior is smoothed)
    bool band_covers_interior = false;
    /// per locally relevant dof: 0 Eulerian, 1 Lagrangian, 2 band,
    /// 3 prescribed
    std::vector<unsigned char>          node_class;
    std::unique_ptr<MeshSmoother<dim>> smoother;
    /// the cells a remap's target can fold: those with a node that is not
    /// Eulerian, or of a poor reference shape (an Eulerian cell's target is
    /// its reference cell translated)
    std::vector<unsigned int> foldable_cells;
    /// the largest distance of a band dof from its Eulerian position over
    /// the run, m (local; material_summary() reduces)
    double band_departure = 0.;
    /// remaps whose target was relaxed because it folded a cell
    unsigned int relaxed_remaps = 0;
    /// remaps whose folding target the band's nodes untangled
    unsigned int untangled_remaps = 0;
    unsigned int remap_interval = 1;
    typename CellRemap<dim>::Reconstruction remap_reconstruction =
      CellRemap<dim>::Reconstruction::limited_linear;
    MaterialRegion<dim> material_region;
    bool                has_void = false;
    double              minimum_volume_fraction = 1e-3;
    /// A cell of a body with void carries stress (and sets the time step)
    /// where it has mass and at least the minimum volume fraction
    bool
    carries_stress(const unsigned int c) const
    {
      return state.mass[c] > 0. && state.volume_fraction[c] >= minimum_volume_fraction;
    }
    /// ALE/Momentum averaging fraction: below it a cell hands out its
    /// momentum partly by its mean velocity (remap_to_reference)
    double              momentum_averaging_fraction = 0.1;
    /// ALE/Keep void from the boundary (CellRemap::keep_void_from_boundary)
    bool keep_boundary_void = true;
    /// how a mixed cell shares a volume change (ALE/Mixed-cell closure)
    MixedCellClosure mixed_cell_closure = MixedCellClosure::equal_strain_in_tension;
    /// ALE/Mixed-cell stress = traction-free interface: a mixed cell's
    /// material exerts no traction on its interface with the void
    /// (interface_traction.h)
    bool traction_free_interface = false;
    /// the thickness of a void layer below which that traction is only
    /// partly taken out (ALE/Traction-free gap, m; 0: all of it at any void)
    double traction_free_gap = 0.;
    /// ALE/Mixed-cell relaxation = zero pressure: a mixed cell's material
    /// expands to MaterialModel::zero_pressure_density() before void opens
    bool relax_to_zero_pressure = false;
    /// ALE/Traction-free closure = layered (compute_kinematics)
    bool layered_interface = false;
    std::optional<dealii::Point<dim>> chord_origin;
    /// the largest nodal mass at t = 0 (the scale of "light" nodes)
    double              full_node_mass = 0.;
    std::unique_ptr<dealii::FunctionParser<dim>> tracking_displacement;
    /// Tracking = centre of mass: the body followed and its centre of mass
    /// when tracking began
    std::string                tracked_body;
    const LagrangianBody<dim> *tracked   = nullptr;
    dealii::Point<dim>         tracked_origin;
    /// index of the history variable "failed" (fractured material opens
    /// void), or n_history if the material has none
    unsigned int failed_history = 0;
    /// the index of the material's history variable `name` in a cell's
    /// history, or state.n_history if the material has none of that name
    unsigned int
    history_index(const std::string &name) const;
    /// Numerics/Erosion strain (0 = off), the plastic-strain history
    /// variable, the eroded cells and their count and mass
    double                  erosion_strain         = 0.;
    double                  erosion_angle          = 0.; ///< radians
    unsigned int            plastic_strain_history = 0;
    std::vector<char>       eroded;
    unsigned int            n_eroded    = 0;
    unsigned int            n_cut_off   = 0; ///< of n_eroded: cut off by the others
    double                  eroded_mass = 0.;
    /// active cell index -> owned cell number (-1: not owned)
    std::vector<int>        cell_of_active_index;
    double deposit_energy;
    double deposit_radius;
    std::unique_ptr<dealii::FunctionParser<dim>> deposit_distance;

    // mesh and numbering
    dealii::parallel::distributed::Triangulation<dim> triangulation;
    dealii::FESystem<dim>                             fe;
    dealii::DoFHandler<dim>                           dof_handler;
    dealii::AffineConstraints<double>                 hanging_node_constraints;

    // flat arrays (the "offline data")
    std::vector<unsigned int> cell_dofs; // [cell][vertex][component], local
    std::vector<unsigned int> cell_active_index;
    std::vector<dealii::Point<dim>> cell_reference_centre;
    std::vector<double>       inverse_mass; // owned dofs
    std::vector<char>         is_constrained; // owned dofs
    std::vector<unsigned char> dof_component; // owned dofs
    std::vector<char>         velocity_is_set; // owned dofs with a velocity BC
    std::vector<ConstrainedDof> constrained_dofs; // locally relevant
    std::vector<unsigned int> zero_velocity_dofs; // owned
    std::vector<PrescribedDof> prescribed_dofs;   // owned
    std::vector<PressureFace> pressure_faces;
    unsigned int              n_local_entries = 0;

    // nodal state
    VectorType reference_position, position, velocity, force, mass,
      external_force;

    // corner forces of each cell (stress and q; hourglass), [cell][vertex][i]
    std::vector<double> corner_force, hourglass_corner_force;
    // the stiffness form's generalized hourglass stress, [cell][mode][i]
    std::vector<double> hourglass_stress, saved_hourglass_stress;
    VectorType          velocity_before_kick;
    // v^{n-1/2}; this step's contact velocity changes
    VectorType drift_velocity, contact_velocity_change;
    double     half_step      = 0.;
    bool       contact_active = false;

    // cell state and per-step scratch
    CellState         state;
    StepKinematics    kinematics;
    std::vector<double> characteristic_length;
    /// per cell with material: its geometry at the end of the step
    /// (compute_kinematics), which the forces take at the same positions
    std::vector<CellGeometry<dim>> end_geometry;
    double            local_time_step = 0.;

    // the remap of an Eulerian body
    RemapTopology<dim>               remap_topology;
    std::unique_ptr<CellRemap<dim>>  cell_remap;
    unsigned int                     steps_since_remap = 0;
    std::vector<double>              initial_cell_mass;
    /// Per cell: the lumped-mass fractions that built the nodal masses (at
    /// set-up, then at each remap's new mesh). The remap's cell velocities
    /// are taken with these, not with the fractions of the cells' shape
    /// after the Lagrangian step, so that they carry exactly the nodal
    /// momentum: sum_c M_c sum_k w_ck v_k = sum_k m_k v_k.
    std::vector<std::array<double, n_vertices>> corner_mass_fractions;
    /// The remap's specific fields, interleaved per cell, before and after
    /// (kept: set and read on the carried cells only, a SHISM target being
    /// mostly void)
    std::vector<double> carried_fields, carried_fields_new;

    // last good state, restored when a step fails
    VectorType saved_position, saved_velocity, saved_force;
    CellState  saved_state;

    // work booked by each mechanism (local sums; ledger() reduces)
    double hourglass_work = 0.;
    double viscous_work   = 0.;
    double damping_work   = 0.;
    double external_work  = 0.;
    double contact_work   = 0.;
    double remap_dissipation = 0.;
    double outflow_energy    = 0.;
    double outflow_mass      = 0.;
    /// the part of outflow_mass through the prescribed boundaries
    double prescribed_outflow_mass = 0.;
    std::array<double, 3> outflow_momentum{{0., 0., 0.}};
    std::array<double, 3> support_impulse{{0., 0., 0.}};
  };
} // namespace shism
