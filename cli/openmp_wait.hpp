#pragma once
// How long the OpenMP threads of a case spin at a barrier before they sleep. libgomp's default spin
// lets a case on two threads run 2 to 4 times slower than one thread when another program holds a core
// (each thread waits out its partner's whole time slice spinning); build/pendular shortens the spin
// unless the user chose a wait policy (tests/bench/README.md, "Two threads beside another program").
#include <string>

namespace pendular::cli {

// The spin build/pendular sets (GOMP_SPINCOUNT) when neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT is set.
inline constexpr const char* default_openmp_spin_count = "1000";

// Called first in main: when the user chose no wait setting, starts the program again with
// GOMP_SPINCOUNT set (libgomp has read its environment before main); returns only otherwise.
void choose_openmp_spin(char** argv);

// The wait setting in force, as one would set it: "GOMP_SPINCOUNT=1000", "OMP_WAIT_POLICY=passive", ...
std::string openmp_wait_setting();

}  // namespace pendular::cli
