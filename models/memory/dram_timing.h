// Timing and size of one DRAM channel. Paper §4: each DRAM "is capable of
// delivering one 192-bit word per cycle and also operates at 500MHz"; the rest
// is not given and is an assumption, stated next to its default.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bvh::mem {

// Which timing a channel has (dram.model); memory/channel_timing.h.
enum class DramModel { simple, ddr };
const char* to_string(DramModel m);

// The DDR controller model (memory/ddr_controller.h). Every value is in cycles
// of the DRAM clock (DramTiming::clock_period_ns) and comes from one JEDEC DDR3
// speed bin, JESD79-3F DDR3-1066F (7-7-7), run at tCK = 2.0 ns: that bin allows
// 1.875 ns <= tCK < 2.5 ns with CL 7 / CWL 6, so the paper's 500 MHz DRAM clock
// is legal. Nanosecond values are rounded up to whole cycles (written "ns -> cycles").
// The channel is six x16 devices of 2 Gb (96 data bits, like Micron MT41J128M16
// or Samsung K4B2G1646): 96 bits at two transfers per clock is the paper's one
// 192-bit word per 500 MHz cycle (24 bytes per cycle, 12e9 B/s).
struct DdrTiming {
    unsigned cl = 7;     // CAS (read) latency: tAA 13.125 ns -> 7 (DDR3-1066F, CL 7 at 1.875 <= tCK < 2.5)
    unsigned cwl = 6;    // CAS write latency: JESD79-3 CWL 6 for 1.875 <= tCK < 2.5 ns
    unsigned trcd = 7;   // ACT to READ/WRITE: 13.125 ns -> 7 (DDR3-1066F)
    unsigned trp = 7;    // PRE to ACT: 13.125 ns -> 7 (DDR3-1066F)
    unsigned tras = 19;  // ACT to PRE: 37.5 ns -> 19 (DDR3-1066)
    unsigned trc = 26;   // ACT to ACT, same bank: 50.625 ns -> 26 (DDR3-1066F)
    unsigned trrd = 5;   // ACT to ACT, other bank: max(4 nCK, 10 ns) -> 5 (DDR3-1066, 2 KB page of x16)
    unsigned tfaw = 25;  // window of four ACTs: 50 ns -> 25 (DDR3-1066, 2 KB page)
    unsigned tccd = 4;   // column command to column command: 4 nCK (JESD79-3)
    unsigned twr = 8;    // end of write data to PRE: 15 ns -> 8
    unsigned twtr = 4;   // end of write data to READ: max(4 nCK, 7.5 ns) -> 4
    unsigned trtp = 4;   // READ to PRE: max(4 nCK, 7.5 ns) -> 4
    // READ to WRITE: JESD79-3 gives RL + tCCD + 2 nCK - WL (BL8, AL 0) = 7 + 4 + 2 - 6 = 7.
    unsigned trtw = 7;
    unsigned trefi = 3900;      // REF to REF: 7.8 us (0-85 C) -> 3900
    unsigned trfc = 80;         // REF to ACT: 160 ns for 2 Gb devices -> 80
    unsigned burst_length = 8;  // BL8: one burst is 8 transfers = 4 cycles = 96 bytes of the 96-bit channel
    unsigned banks = 8;         // DDR3: 8 banks
    unsigned columns =
        1024;  // per row: 2 Gb x16 has column address A0-A9 (2 KB page per device, 12 KB per channel row)
    // Requests of one initiator the controller holds at once: a request is not
    // seen before the one `queue_depth` earlier from the same initiator has
    // completed. Assumption: 8, four times the upper builder's read-ahead of 2
    // bursts (twice its 4-burst write buffer), so the standard instantiation is
    // not limited by it (DRAMSys's
    // example controllers use request buffers of this order).
    unsigned queue_depth = 8;
};

struct DramTiming {
    DramModel model = DramModel::ddr;  // the DDR controller model; `simple` is the fixed-latency bus below
    unsigned bytes_per_cycle = 24;     // one 192-bit word per cycle (paper §4: just over 11 GB/s)
    double clock_period_ns = 2.0;      // 500 MHz (paper §4)
    // Simple model: cycles from a request to its first word. Assumption: 20
    // cycles = 40 ns, about a DDR3 row miss (tRCD + CL) plus the controller.
    unsigned latency_cycles = 20;
    // Largest transaction, in words; a longer one gets TLM_BURST_ERROR_RESPONSE
    // and initiators cut their streams into bursts of this size (both models).
    // Assumption: 16 words = 384 bytes, four DDR3 bursts of one open row.
    unsigned burst_words = 16;
    // Simple model: dead cycles on the data bus when it changes direction. Assumption: 4 (tWTR-like).
    unsigned turnaround_cycles = 4;
    // Address space of the channel. Assumption (the paper gives no DRAM size):
    // what the channel of the DDR model holds, six x16 devices of 2 Gb
    // (ddr_controller.h): 12 Gb = 1.5 GiB. It holds a 10M-triangle scene with
    // two trees (scenes/gltf_loader.h); the store is sparse, so the size costs
    // no host memory.
    uint64_t size_bytes = uint64_t(3) << 29;
    DdrTiming ddr;

    std::vector<std::string> problems() const;
};

}  // namespace bvh::mem
