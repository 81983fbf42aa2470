#pragma once

#include <shism/lagrange/energy_ledger.h>

#include <fstream>
#include <string>

namespace shism
{
  /// The time history of a run as CSV (written by rank 0 only).
  class HistoryWriter
  {
  public:
    HistoryWriter(const std::string &filename, bool active);

    void
    write(unsigned int step, double time, double dt, const EnergyLedger &ledger,
          double energy_error, double mass_error, double penetration_ratio);

    void
    flush();

  private:
    std::ofstream out;
  };
} // namespace shism
