#pragma once
// Descriptions (name, phases, parameters, factory) of every effect; one file per effect.
#include "engine/effects/effect.hpp"

namespace cellsim::effects {

EffectInfo continuityDensityInfo();   // continuity_density.cpp   MODEL §2.7 option 1
EffectInfo pressureInfo();            // pressure.cpp             MODEL §2.6 (+ §4.4.1 background pressure)
EffectInfo morrisViscosityInfo();     // morris_viscosity.cpp     MODEL §2.9 option M
EffectInfo wallFluidContactInfo();    // wall_fluid_contact.cpp   MODEL §2.4, §0.4 P5
EffectInfo wallSpringInfo();          // wall_spring.cpp          MODEL §2.1
EffectInfo wallDashpotInfo();         // wall_dashpot.cpp         MODEL §2.2
EffectInfo wallBendingInfo();         // wall_bending.cpp         MODEL §2.3
EffectInfo wallWallRepulsionInfo();   // wall_wall_repulsion.cpp  MODEL §2.5
EffectInfo lamellaBondsInfo();        // lamella_bonds.cpp        TISSUE §T2
EffectInfo lamellaFailureInfo();      // lamella_failure.cpp      TISSUE §T2 (optional failure)
EffectInfo settlingDampingInfo();     // settling_damping.cpp     MODEL §0.4 P9
EffectInfo wallMassScalingInfo();     // wall_mass_scaling.cpp    MODEL §5.3, §0.4 P9
EffectInfo leapfrogInfo();            // leapfrog.cpp             MODEL §5.1
EffectInfo xsphInfo();                // xsph.cpp                 MODEL §2.10, §0.4 P7
EffectInfo osmoticTransportInfo();    // osmotic_transport.cpp    MODEL §3, §0.4 P1
EffectInfo cellToCellTransportInfo(); // cell_to_cell_transport.cpp TISSUE §T3
EffectInfo smoothingRescaleInfo();    // smoothing_rescale.cpp    MODEL §4.4.1 step 5, §4.4.2
EffectInfo wallContractionInfo();     // wall_contraction.cpp     MODEL §4.3, §4.4.2
EffectInfo shepardDensityInfo();      // shepard_density.cpp      MODEL §2.7 option 2, §4.4.2
EffectInfo drySolidsInfo();           // dry_solids.cpp           docs/drying.md (dry matter, apple 86.67 % water)
EffectInfo turgorLawInfo();           // turgor_law.cpp           MODEL §4.3 (prescribed turgor-moisture law)
EffectInfo wallStiffeningInfo();      // wall_stiffening.cpp      MODEL §4.3 (wall stiffness with moisture)
EffectInfo rigidPlatesInfo();         // rigid_plates.cpp         docs/compression.md (MODEL §2.4/§2.5 contact)
EffectInfo probeInfo();               // probe.cpp                docs/compression.md (the app's mouse indenter)

}  // namespace cellsim::effects
