// Area of an instantiation at 65 nm, the method of paper §4.5 (Tables 3 and 4):
// count the FP cores and the register bytes of each unit, size the primitive
// buffers, add 35 % of the FP area for control and 69 % of everything for
// wiring, and price it all with the paper's 65 nm figures per core. The counts
// are functions of P, B, T, the buffer capacity, S and R; for the standard
// instantiation they are Table 3, and the area is Table 4 (31.88 mm2). Plain
// C++, no SystemC: the same numbers for a simulated run and for a what-if.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace bvh::cost {

// The FP core classes of Table 3, in its row order.
enum class FpClass : unsigned { add, sub, mul, inv, cmp };
constexpr unsigned kFpClasses = 5;
const char* to_string(FpClass c);

struct FpCores {
    std::array<uint64_t, kFpClasses> n{};
    uint64_t& operator[](FpClass c) { return n[static_cast<unsigned>(c)]; }
    uint64_t operator[](FpClass c) const { return n[static_cast<unsigned>(c)]; }
    FpCores& add(const FpCores& o, uint64_t times = 1);
};
FpCores fp_cores(uint64_t add, uint64_t sub, uint64_t mul, uint64_t inv, uint64_t cmp);

// The stack depth Table 3's 10 KB of thread registers per partitioning unit
// hold beside the context (params/subtree_config.h derives it: 462 elements of
// 707 bits and one element's worth of context in 40 KB per thread at P = 4).
constexpr unsigned kStackDepthOf10KB = 462;

// What the area depends on; defaults are the standard instantiation (§4).
struct Instantiation {
    unsigned partitioning_units = 4;  // P
    unsigned bins = 16;               // B per axis
    unsigned threads = 8;             // T (2T SAH calculators per subtree builder)
    unsigned buffer_capacity = 2048;  // primitives per buffer
    unsigned subtree_builders = 2;    // S
    unsigned ram_pairs = 2;           // R (the upper builder's partitioning units)
    // Elements of a subtree builder thread's wide stack and of the upper
    // builder's stack (subtree.stack_depth, upper.stack_depth): the thread
    // registers hold them, so they scale the partitioning units' registers.
    unsigned stack_depth = kStackDepthOf10KB, upper_stack_depth = kStackDepthOf10KB;
    std::vector<std::string> problems() const;  // each naming the parameter
};

// Table 3, one column: one unit (the binning column is one set of three
// binning units, one per axis, per partitioning unit).
FpCores partitioning_unit_cores();
FpCores binning_set_cores();
FpCores sah_calculator_cores(unsigned blocks);  // blocks: partitioning units it listens to
// 10 KB per thread at a stack of kStackDepthOf10KB elements, in proportion to
// the stack and its context (stack_depth + 1) otherwise, rounded up.
uint64_t partitioning_unit_register_bytes(unsigned threads, unsigned stack_depth = kStackDepthOf10KB);
uint64_t binning_set_register_bytes();
uint64_t sah_calculator_register_bytes(unsigned blocks, unsigned bins);
// One primitive buffer: capacity x 27-byte words (§4: a 216-bit word, an AABB and an ID).
constexpr unsigned kPrimitiveWordBytes = 27;
uint64_t primitive_buffer_bytes(unsigned capacity);

struct UnitResources {
    std::string unit;  // "partitioning_unit", "binning_units", "sah_calculator"
    unsigned count = 0;
    FpCores cores_each;
    uint64_t register_bytes_each = 0;
};

// One builder's resources: its units (Table 3's columns) and its buffers.
struct BuilderResources {
    std::vector<UnitResources> units;
    unsigned buffers = 0;
    uint64_t buffer_bytes_each = 0;
    FpCores total_cores() const;
    uint64_t register_bytes() const;
};
BuilderResources subtree_builder_resources(const Instantiation& in);
// The upper builder (§3.2.4): R partitioning units, R sets of binning units
// and one SAH calculator pair over R blocks, one thread context, no
// primitive buffers (it uses the RAM pairs).
BuilderResources upper_builder_resources(const Instantiation& in);

// The paper's 65 nm figures (Table 4; per core from Spjut et al. 2009, the
// buffer from CACTI, the overheads from Nah et al. 2011).
struct AreaLibrary {
    std::array<double, kFpClasses> fp_mm2{0.003, 0.003, 0.01, 0.11, 0.00072};
    double register_file_mm2 = 0.019;  // one 4 KB register file
    uint64_t register_file_bytes = 4096;
    // CACTI's 0.94 mm2 for a 55296-byte direct-mapped cache with 27-byte lines
    // (§4.5). Other sizes: area linear in bits, i.e. CACTI's mm2 per bit at the
    // paper's size kept (the bit-cell array grows with the bits; what CACTI
    // adds around it, decoders, sense amplifiers and the cache's tags, is
    // taken to grow in proportion). The paper calls its figure an overestimate
    // for a plain RAM; linear scaling keeps that bias at every size.
    double buffer_mm2 = 0.94;
    uint64_t buffer_reference_bytes = 55296;
    double control_fraction = 0.35;  // of the FP cores' area (§4.5)
    double wiring_fraction = 0.69;   // of FP + registers + buffers + control (§4.5)
};

struct UnitArea {
    std::string unit;
    double fp_mm2 = 0.0, register_mm2 = 0.0;  // all instances of the unit
};

struct AreaBreakdown {
    FpCores cores;
    std::array<double, kFpClasses> fp_mm2{};
    double fp_total_mm2 = 0.0;
    double register_files = 0.0;  // 4 KB register-file equivalents (Table 4: 120)
    double registers_mm2 = 0.0, buffers_mm2 = 0.0, control_mm2 = 0.0, wiring_mm2 = 0.0;
    double total_mm2 = 0.0;
    unsigned buffers = 0;
    std::vector<UnitArea> units;
};
AreaBreakdown area_of(const BuilderResources& r, const AreaLibrary& lib = {});

struct InstantiationArea {
    AreaBreakdown subtree_builder;  // one of them
    AreaBreakdown upper_builder;
    unsigned subtree_builders = 0;
    double total_mm2 = 0.0;  // S subtree builders + the upper builder
};
// Throws std::invalid_argument naming the parameter for an impossible instantiation.
InstantiationArea instantiation_area(const Instantiation& in, const AreaLibrary& lib = {});

}  // namespace bvh::cost
