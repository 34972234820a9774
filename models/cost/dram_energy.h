// DRAM energy by the method of Micron's technical note TN-41-01, "Calculating
// Memory System Power for DDR3": from a device's IDD currents and timings,
// the energy of each activate/precharge pair, of each read and write burst and
// of each refresh, plus the background (standby) power over the time. A
// channel of the model is a rank of DDR3 devices wide enough for its word.
// I/O and termination power (TN-41-01's DQ and ODT terms) are left out: they
// depend on the board's termination, which the model does not have.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bvh::cost {

// What a channel did: the energy model's input. A DDR controller model counts
// these per channel; until then they are estimated from bytes (`estimated`).
struct DramCommandCounts {
    uint64_t activates = 0, precharges = 0;
    uint64_t read_bursts = 0, write_bursts = 0;
    uint64_t refreshes = 0;
    uint64_t cycles = 0;  // the time the background power is charged for, in DRAM clocks
    uint64_t bytes_read = 0, bytes_written = 0;
    bool estimated = false;  // activates, precharges and bursts derived from bytes
};

// One DDR3 device. Defaults: Micron MT41J64M16 (1 Gb, x16), speed grade -187E
// (DDR3-1066), IDD values of its data sheet (the ones DRAMSys and DRAMPower
// ship as MICRON_1Gb_DDR3-1066_16bit_G); timings in ns from its tCK of 1.876 ns
// (tRAS 20, tRC 27, tRFC 59, tREFI 4160 clocks). The model's channel runs at
// 500 MHz (DDR3-1000); the -187E currents are the nearest grade's, slightly high.
struct DramDevice {
    std::string name = "Micron MT41J64M16 -187E (1Gb x16 DDR3-1066)";
    double vdd = 1.5;                           // V
    double idd0_ma = 75.0;                      // one bank activate-precharge, every tRC
    double idd2n_ma = 35.0;                     // precharge standby
    double idd3n_ma = 45.0;                     // active standby
    double idd4r_ma = 140.0, idd4w_ma = 155.0;  // burst read / write
    double idd5_ma = 160.0;                     // burst refresh
    double tras_ns = 37.52, trc_ns = 50.65, trfc_ns = 110.7, trefi_ns = 7804.0;
    unsigned width_bits = 16;
    unsigned burst_length = 8;  // BL8: 4 clocks
    uint64_t row_bytes = 2048;  // page: 1024 columns x 16 bits
};

// A channel: `devices` devices side by side (the word of one DDR beat).
struct DramRank {
    DramDevice device;
    unsigned devices = 6;  // 24 bytes per 500 MHz clock = 96 bits per beat = 6 x16
    double clock_period_ns = 2.0;
    uint64_t burst_bytes() const { return uint64_t(devices) * device.width_bits / 8 * device.burst_length; }
    uint64_t row_bytes() const { return uint64_t(devices) * device.row_bytes; }
};
// The rank for a channel of `bytes_per_cycle` (two beats per clock) at the given clock.
DramRank dram_rank_for(unsigned bytes_per_cycle, double clock_period_ns, const DramDevice& d = {});

struct DramEnergy {
    double activate_nj = 0.0, read_nj = 0.0, write_nj = 0.0, refresh_nj = 0.0, background_nj = 0.0;
    double total_nj() const { return activate_nj + read_nj + write_nj + refresh_nj + background_nj; }
    double dynamic_nj() const { return activate_nj + read_nj + write_nj; }  // what the accesses add
    DramEnergy& operator+=(const DramEnergy& o);
};

// TN-41-01's per-command energies for one rank, in nJ.
double activate_energy_nj(const DramRank& r);  // one ACT with its PRE
double read_burst_energy_nj(const DramRank& r);
double write_burst_energy_nj(const DramRank& r);
double refresh_energy_nj(const DramRank& r);
double background_power_w(const DramRank& r);  // active standby: an open-page controller keeps rows open

DramEnergy dram_energy(const DramCommandCounts& c, const DramRank& r);

// The estimate used while the channel model has no command counters: bursts
// from bytes (each transaction's bytes in whole bursts cannot be told apart
// per initiator, so the bytes are divided by the burst size, rounded up);
// activates one per row's worth of bytes (the builder streams: each row is
// opened once per pass); refreshes one per tREFI of the time.
DramCommandCounts estimate_dram_commands(uint64_t bytes_read, uint64_t bytes_written, uint64_t cycles,
                                         const DramRank& r);
// The same for `reads` dependent reads at scattered addresses (the traversal
// stub's node fetches): each opens its row (one activate per read) and takes
// whole bursts.
DramCommandCounts estimate_random_reads(uint64_t reads, uint64_t bytes, uint64_t cycles, const DramRank& r);

}  // namespace bvh::cost
