// Exact on-air durations of 802.11b/a/g PPDUs and the PHY-dependent MAC
// timing parameters (slot, SIFS, DIFS, EIFS, contention window bounds).
//
// All results are whole microseconds, computed in integer arithmetic, so
// they are exact and identical on every platform. Clause numbers refer to
// IEEE Std 802.11-2016 (Clause 15 DSSS, 16 HR/DSSS, 17 OFDM, 18 ERP).
#pragma once

#include <array>
#include <cstdint>

#include "swarmnet/core/enum-names.h"
#include "swarmnet/core/time.h"
#include "swarmnet/wifi/phy/wifi-mode.h"

namespace swarmnet {

// DSSS/HR-DSSS PLCP format. OFDM modes have a single format and ignore this.
enum class Preamble {
  kLong,   // 144 us preamble + 48 us header, both at 1 Mbit/s (Clause 15/16)
  kShort,  // 72 us preamble at 1 Mbit/s + 24 us header at 2 Mbit/s (§16.2.2.3)
};

template <>
struct EnumNames<Preamble> {
  static constexpr std::array<EnumName<Preamble>, 2> kTable{{
      {Preamble::kLong, "long"},
      {Preamble::kShort, "short"},
  }};
};

// An ACK or CTS MPDU: frame control, duration, RA, FCS (802.11-2016 §9.3.1).
inline constexpr uint32_t kAckBytes = 14;

// The short PLCP cannot carry a 1 Mbit/s PSDU (its header already runs at
// 2 Mbit/s, §16.2.2.3), so a 1 Mbit/s frame always goes out with the long
// preamble; OFDM has no choice either. Every function below applies this.
Preamble EffectivePreamble(const WifiMode& mode, Preamble requested);

// aPreambleLength: 144 / 72 us (DSSS long / short), 16 us (OFDM, ERP-OFDM).
Time PreambleDuration(const WifiMode& mode, Preamble preamble);
// aPLCPHeaderLength: 48 / 24 us (DSSS long / short), 4 us OFDM SIGNAL symbol.
Time PlcpHeaderDuration(const WifiMode& mode, Preamble preamble);
// Bits in the PLCP header: 48 (SIGNAL, SERVICE, LENGTH, CRC) for DSSS,
// 24 for the OFDM SIGNAL field.
uint32_t PlcpHeaderBits(const WifiMode& mode);
// The mode the PLCP header is sent at: 1 Mbit/s DBPSK (long), 2 Mbit/s
// DQPSK (short), 6 Mbit/s BPSK r=1/2 for the OFDM SIGNAL field. Taken from
// the same standard's table as `mode`.
const WifiMode& PlcpHeaderMode(const WifiMode& mode, Preamble preamble);

// OFDM: N_SYM = ceil((16 + 8*L + 6) / N_DBPS), SERVICE + PSDU + tail bits
// (§17.3.5.4, pad bits). 0 for DSSS modes.
uint32_t OfdmSymbolCount(const WifiMode& mode, uint32_t psdu_bytes);

// Time from the end of the PLCP header to the end of the PPDU, signal
// extension excluded. DSSS/HR-DSSS: ceil(8*L / R) us, the value carried in
// the LENGTH field (§16.2.3.5 / §16.3.4); OFDM: 4 us * N_SYM.
Time PayloadDuration(const WifiMode& mode, uint32_t psdu_bytes);

// 6 us of idle after an ERP-OFDM PPDU (aSignalExtension, Clause 18 ERP), which
// lets 802.11g keep the 10 us SIFS of 802.11b; zero for other classes.
Time SignalExtension(const WifiMode& mode);

// TXTIME of a PPDU carrying `psdu_bytes` (the MPDU including FCS):
// preamble + PLCP header + payload + signal extension (HR/DSSS TXTIME §16.3.4,
// OFDM TXTIME §17.4.3, ERP TXTIME in Clause 18).
Time PpduDuration(const WifiMode& mode, Preamble preamble, uint32_t psdu_bytes);

// The HR/DSSS LENGTH field (microseconds) and, at 11 Mbit/s, the length
// extension bit of the SERVICE field, which lets the receiver recover the
// octet count that ceil() made ambiguous (§16.2.3.5):
//   LENGTH = ceil(8*L / R);  ext = (R == 11) && (LENGTH - 8*L/11 >= 8/11).
struct DsssLengthField {
  uint32_t length_us;
  bool length_extension;
};
DsssLengthField DsssLength(const WifiMode& mode, uint32_t psdu_bytes);
// Receiver side: octets = floor(LENGTH * R / 8) - ext.
uint32_t DsssPsduBytes(const WifiMode& mode, DsssLengthField field);

// 802.11g slot time: the long one (20 us) interoperates with 802.11b stations;
// the short one (9 us) is only allowed when every station in the BSS is ERP.
enum class ErpSlot { kLong, kShort };

struct MacTiming {
  Time slot;
  Time sifs;
  Time difs;  // SIFS + 2 * slot (§10.3.2.3.5)
  Time eifs;  // SIFS + DIFS + ACK at the lowest mandatory rate (§10.3.2.3.7)
  uint32_t cw_min;
  uint32_t cw_max;
};

// The PHY characteristics tables of Clauses 15, 16, 17 and 18:
//   802.11b: slot 20, SIFS 10, CW 31..1023
//   802.11a: slot 9, SIFS 16, CW 15..1023
//   802.11g: slot 20 (long) / 9 (short), SIFS 10, CW 31..1023 with the long
//            slot (a BSS with 802.11b stations), 15..1023 with the short slot.
MacTiming MacTimingFor(WifiStandard standard, ErpSlot slot = ErpSlot::kLong);

}  // namespace swarmnet
