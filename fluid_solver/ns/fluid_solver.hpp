// The incompressible Navier-Stokes solver (paper eqs. 1-2, constant rho, mu):
// a fractional-step method with three low-storage Runge-Kutta stages
// (Wray's coefficients) for advection, Crank-Nicolson (or RK3-explicit)
// viscous terms, and a pressure projection at every stage. Gravity is taken
// out through the hydrostatic pressure: p is P - rho g.x.
#pragma once

#include <mpi.h>

#include <array>
#include <memory>
#include <string>

#include "core/config.hpp"
#include "core/field.hpp"
#include "core/grid.hpp"
#include "ns/operators.hpp"
#include "ns/poisson_fft.hpp"
#include "ns/viscous_factored.hpp"

namespace gibm {

// A body force applied to the predicted velocity in every stage: the hook the
// immersed boundary fills (eq. 2's rho f). stage_dt is the stage's share of
// the step (alpha_k dt); time is the time at the start of the step.
//
// It acts twice per stage: on the increment before the implicit viscous solve
// (so that the viscous step already sees the force, which matters when
// nu dt/dx^2 is not small) and on the velocity after it.
class StageForcing {
 public:
  virtual ~StageForcing() = default;
  // increment: the predictor's dV before the viscous solve; velocity + dV is
  // the explicit estimate of the predicted velocity. Adds the force's share.
  virtual void apply_to_increment(const FlowFields& velocity, FlowFields& increment, double stage_dt) = 0;
  virtual void apply(FlowFields& velocity, double stage_dt, double time) = 0;
};

struct FlowDiagnostics {
  double kinetic_energy = 0;  // J: 1/2 rho sum |V|^2 dV
  double max_divergence = 0;  // 1/s, max |div V| over cells
  double cfl = 0;             // dt max(|u|/dx + |v|/dy + |w|/dz)
};

class FluidSolver {
 public:
  // wisdom_file: FFTW wisdom of this rank, imported before planning when it
  // exists and saved after. FFTW_MEASURE picks plans by timing, so a
  // restarted run needs the same wisdom to repeat the run bit for bit.
  FluidSolver(const SolverConfig& config, MPI_Comm comm, const std::string& wisdom_file = "");

  // Advances one fluid step dt_f. Throws RunError when the step would be
  // unstable (advective or explicit-viscous limit) or the flow is not finite.
  void step();

  // Checks the time-step limits for the current velocity; throws RunError
  // naming the limit when dt exceeds it. Returns the CFL number.
  double check_time_step() const;
  // The CFL number checked at the start of the last step() (0 before the first).
  double cfl() const { return cfl_; }

  FlowDiagnostics diagnostics() const;
  double max_divergence() const;

  const Grid& grid() const { return grid_; }
  const Slab& slab() const { return slab_; }
  const SolverConfig& config() const { return config_; }
  const BoundaryConditions& boundaries() const { return config_.bc; }
  MPI_Comm comm() const { return comm_; }
  FlowFields& fields() { return state_; }
  const FlowFields& fields() const { return state_; }
  double time() const { return time_; }
  long step_count() const { return step_; }
  void set_time(double t, long step) { time_ = t, step_ = step; }
  // passes: forcing-projection passes per stage (multi-direct forcing); more
  // passes hold the rigid motion inside the particles more tightly.
  void set_forcing(StageForcing* forcing, int passes = 1) { forcing_ = forcing, forcing_passes_ = passes; }
  // Full pressure P = p + rho g.x (Pa) at the centre of local cell (i, jl, k).
  double full_pressure(int i, int jl, int k) const;
  // Seconds spent in FFTs and in the whole of step(), since construction.
  double fft_seconds() const;
  double step_seconds() const { return step_seconds_; }

 private:
  SolverConfig config_;
  MPI_Comm comm_;
  Grid grid_;
  Slab slab_;
  Stencil stencil_;
  FlowFields state_, rhs_, rhs_old_, delta_;
  Field phi_;
  mutable Field divergence_;  // scratch of max_divergence()
  std::unique_ptr<PoissonFFT> poisson_;
  std::array<std::unique_ptr<PoissonFFT>, 3> helmholtz_;           // diffusion implicit: exact solve
  std::array<std::unique_ptr<FactoredViscousSolve>, 3> factored_;  // diffusion factored
  void project(double stage_dt, bool implicit);
  StageForcing* forcing_ = nullptr;
  int forcing_passes_ = 1;
  double time_ = 0.0;
  double cfl_ = 0.0;
  long step_ = 0;
  double step_seconds_ = 0.0;
};

}  // namespace gibm
