// ns-2's classic MANET radio as numbers: the PHY's (WifiPhyConfig::Ns2WaveLan)
// and the propagation it was set for (two-ray ground, 1.5 m antennas). Plain
// constants, so the PHY and the propagation models need not include each
// other to share them.
#pragma once

namespace swarmnet {

// ns-2's default wireless PHY: "the 914MHz Lucent WaveLAN DSSS radio
// interface" (ns-2 tcl/lib/ns-default.tcl, Phy/WirelessPhy and
// Antenna/OmniAntenna defaults), the setting of the classic 250 m / 550 m
// receive / carrier-sense ranges under two-ray ground. The dBm values are
// 10 log10(W / 1 mW) of ns-2's watt values (checked in the tests).
struct Ns2WaveLanPreset {
  static constexpr double kFrequencyHz = 914e6;       // freq_
  static constexpr double kTxPowerW = 0.28183815;     // Pt_
  static constexpr double kTxPowerDbm = 24.49999779;  // 10 log10(281.83815 mW)
  static constexpr double kRxThresholdW = 3.652e-10;  // RXThresh_: Pr at 250 m
  static constexpr double kRxThresholdDbm = -64.37469231;
  static constexpr double kCsThresholdW = 1.559e-11;  // CSThresh_: Pr at 550 m
  static constexpr double kCsThresholdDbm = -78.07153885;
  static constexpr double kCaptureThresholdDb = 10.0;  // CPThresh_
  static constexpr double kBandwidthHz = 2e6;          // bandwidth_
  static constexpr double kSystemLossDb = 0.0;         // L_ = 1.0
  static constexpr double kAntennaGainDbi = 0.0;       // Gt_ = Gr_ = 1.0
  static constexpr double kAntennaHeightM = 1.5;       // Antenna/OmniAntenna Z_
  static constexpr double kRxRangeM = 250.0;           // nominal ranges the thresholds encode
  static constexpr double kCsRangeM = 550.0;
};

}  // namespace swarmnet
