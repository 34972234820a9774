#include "cost/area_model.h"

#include "parameters/parameter_table.h"

#include <stdexcept>

namespace bvh::cost {

const char* to_string(FpClass c) {
    switch (c) {
        case FpClass::add: return "add";
        case FpClass::sub: return "sub";
        case FpClass::mul: return "mul";
        case FpClass::inv: return "inv";
        case FpClass::cmp: return "cmp";
    }
    return "?";
}

FpCores& FpCores::add(const FpCores& o, uint64_t times) {
    for (unsigned i = 0; i < kFpClasses; ++i) n[i] += o.n[i] * times;
    return *this;
}

FpCores fp_cores(uint64_t add, uint64_t sub, uint64_t mul, uint64_t inv, uint64_t cmp) {
    FpCores c;
    c.n = {add, sub, mul, inv, cmp};
    return c;
}

// The configuration's own ranges (parameters/parameters.def), so that the cost
// model prices what the reader and the simulation accept, and nothing else.
std::vector<std::string> Instantiation::problems() const {
    std::vector<std::string> out;
    config::check_range(out, "subtree.partitioning_units", partitioning_units);
    config::check_range(out, "build.bins", bins);
    config::check_range(out, "subtree.threads", threads);
    config::check_range(out, "subtree.buffer_capacity", buffer_capacity);
    config::check_range(out, "upper.subtree_builders", subtree_builders);
    config::check_range(out, "upper.ram_pairs", ram_pairs);
    config::check_range(out, "subtree.stack_depth", stack_depth);
    config::check_range(out, "upper.stack_depth", upper_stack_depth);
    return out;
}

// The bin-index datapath of one axis (§3.1; Table 3 gives the counts, not the
// datapath, so this is our reading of 1 ADD, 3 SUB, 2 MUL, 1 INV): the centre
// lo + hi (ADD; the factor 1/2 is folded into the node bounds), the node's
// extent max - min (SUB) and its inverse (INV), the scale B / extent (MUL),
// the offset centre - min (SUB), the index offset x scale (MUL), and the clamp
// of the index below B done as a subtraction (SUB). None of it depends on B,
// P or T. The partitioning unit has one such datapath on the split axis, to
// decide the side of each primitive (its bin against the split bin is an
// integer compare, so no FP CMP); a set of binning units has three, one per
// axis (Table 3: 3 ADD, 9 SUB, 6 MUL, 3 INV).
FpCores partitioning_unit_cores() { return fp_cores(1, 3, 2, 1, 0); }
FpCores binning_set_cores() { return fp_cores(3, 9, 6, 3, 0); }

// SAH calculator (§3.2.5, Fig. 2). Comparators: every union of two AABBs takes
// six (a min and a max per axis), and the calculator has 6P of them:
//  (1) P blocks of three buffer/accumulators, each growing the AABB of the bin
//      a primitive falls in: 3P unions;
//  (2) three merge units combining the P partial vectors bin by bin (the
//      blocks dump their bins in order, one per cycle): P - 1 unions per axis,
//      3(P - 1);
//  (3) three evaluators, each sweeping its axis' bins with one running union
//      (left side, then right side through the same union): 3.
// 6 x (3P + 3(P - 1) + 3) = 36P = 144 at P = 4. B does not enter: bins pass one
// per cycle. The evaluators' running minimum and the global minimum (five
// compares) are not in the table's 144; we follow the table.
// Arithmetic, per evaluator: the running box's extents (3 SUB), the half
// area xy + yz + zx (3 MUL, 2 ADD), weighted by its count (1 MUL), the left
// and right terms summed (1 ADD): 3 evaluators give 9 ADD, 9 SUB, 12 MUL, as
// Table 3; no INV (costs are compared, never divided by the node's area).
FpCores sah_calculator_cores(unsigned blocks) { return fp_cores(9, 9, 12, 0, 36ull * blocks); }

// Registers. Table 3: 80 KB per partitioning unit, 4 KB per set of binning
// units, 9 KB per SAH calculator, at P = 4, B = 16, T = 8.
//  - Partitioning unit: the only per-unit state the paper names besides the
//    lower and upper address registers is the thread contexts with their wide
//    stacks (§3.2.1, §3.2.3: ranges per buffer, split, stack and pointer,
//    axis, AABB). Assumption: the 80 KB are those, so they scale with T:
//    10 KB per thread per partitioning unit, and with the stack's depth
//    (10 KB holds kStackDepthOf10KB elements and the context). (The wide
//    stack's ranges are per buffer pair, so the total grows with P through
//    the unit count.)
//  - Binning set: pipeline registers and the child bounds it multiplexes in
//    (§3.2.2). Assumption: independent of the parameters.
//  - SAH calculator: a buffer/accumulator is B bins of a 24-byte AABB and a
//    16-bit count, 416 bytes at B = 16 (§3.2.5); P blocks of three make 4992
//    bytes at P = 4. Assumption: the rest of the 9 KB (4224 bytes; merged
//    vectors, the evaluators' sweep state) scales with the bins: 88 bytes per
//    bin per axis. 3B(26P + 88) = 9216 at P = 4, B = 16.
constexpr uint64_t kKB = 1024;
uint64_t partitioning_unit_register_bytes(unsigned threads, unsigned stack_depth) {
    const uint64_t elements = uint64_t(stack_depth) + 1, of_10kb = kStackDepthOf10KB + 1;
    return (10 * kKB * threads * elements + of_10kb - 1) / of_10kb;
}
uint64_t binning_set_register_bytes() { return 4 * kKB; }
uint64_t sah_calculator_register_bytes(unsigned blocks, unsigned bins) { return 3ull * bins * (26ull * blocks + 88); }
uint64_t primitive_buffer_bytes(unsigned capacity) { return uint64_t(capacity) * kPrimitiveWordBytes; }

FpCores BuilderResources::total_cores() const {
    FpCores c;
    for (const auto& u : units) c.add(u.cores_each, u.count);
    return c;
}

uint64_t BuilderResources::register_bytes() const {
    uint64_t b = 0;
    for (const auto& u : units) b += u.register_bytes_each * u.count;
    return b;
}

namespace {
void check(const Instantiation& in) {
    const auto p = in.problems();
    if (!p.empty()) throw std::invalid_argument("area model: " + p.front());
}
}  // namespace

// Table 3's "# Used": P partitioning units, P sets of binning units, 2T SAH
// calculators (a left/right pair per thread), 2P primitive buffers.
BuilderResources subtree_builder_resources(const Instantiation& in) {
    check(in);
    const unsigned p = in.partitioning_units;
    BuilderResources r;
    r.units.push_back({"partitioning_unit", p, partitioning_unit_cores(),
                       partitioning_unit_register_bytes(in.threads, in.stack_depth)});
    r.units.push_back({"binning_units", p, binning_set_cores(), binning_set_register_bytes()});
    r.units.push_back(
        {"sah_calculator", 2 * in.threads, sah_calculator_cores(p), sah_calculator_register_bytes(p, in.bins)});
    r.buffers = 2 * p;
    r.buffer_bytes_each = primitive_buffer_bytes(in.buffer_capacity);
    return r;
}

// The paper's "about another 5mm2" for R = 2 by "a similar analysis": the same
// units, "only modified slightly" (§3.2.4), one thread context (T = 1 for the
// partitioning units' registers, its stack the upper builder's), one SAH pair
// over R blocks. Its read-ahead
// and write-combining buffers are left out (a few bursts: 1.5 KB at the
// standard read-ahead, within the rounding of the register estimate).
BuilderResources upper_builder_resources(const Instantiation& in) {
    check(in);
    const unsigned r = in.ram_pairs;
    BuilderResources b;
    b.units.push_back(
        {"partitioning_unit", r, partitioning_unit_cores(), partitioning_unit_register_bytes(1, in.upper_stack_depth)});
    b.units.push_back({"binning_units", r, binning_set_cores(), binning_set_register_bytes()});
    b.units.push_back({"sah_calculator", 2, sah_calculator_cores(r), sah_calculator_register_bytes(r, in.bins)});
    return b;
}

AreaBreakdown area_of(const BuilderResources& r, const AreaLibrary& lib) {
    AreaBreakdown a;
    a.cores = r.total_cores();
    for (unsigned i = 0; i < kFpClasses; ++i) {
        a.fp_mm2[i] = double(a.cores.n[i]) * lib.fp_mm2[i];
        a.fp_total_mm2 += a.fp_mm2[i];
    }
    // "register space equivalent to 120 of these" (§4.5): equivalents, so a
    // fraction of a register file counts as that fraction of its area.
    a.register_files = double(r.register_bytes()) / double(lib.register_file_bytes);
    a.registers_mm2 = a.register_files * lib.register_file_mm2;
    a.buffers = r.buffers;
    a.buffers_mm2 = r.buffers * lib.buffer_mm2 * double(r.buffer_bytes_each) / double(lib.buffer_reference_bytes);
    a.control_mm2 = lib.control_fraction * a.fp_total_mm2;
    a.wiring_mm2 = lib.wiring_fraction * (a.fp_total_mm2 + a.registers_mm2 + a.buffers_mm2 + a.control_mm2);
    a.total_mm2 = a.fp_total_mm2 + a.registers_mm2 + a.buffers_mm2 + a.control_mm2 + a.wiring_mm2;
    for (const auto& u : r.units) {
        UnitArea ua{u.unit, 0.0, 0.0};
        for (unsigned i = 0; i < kFpClasses; ++i) ua.fp_mm2 += double(u.cores_each.n[i] * u.count) * lib.fp_mm2[i];
        ua.register_mm2 =
            double(u.register_bytes_each * u.count) / double(lib.register_file_bytes) * lib.register_file_mm2;
        a.units.push_back(ua);
    }
    return a;
}

InstantiationArea instantiation_area(const Instantiation& in, const AreaLibrary& lib) {
    InstantiationArea out;
    out.subtree_builder = area_of(subtree_builder_resources(in), lib);
    out.upper_builder = area_of(upper_builder_resources(in), lib);
    out.subtree_builders = in.subtree_builders;
    out.total_mm2 = in.subtree_builders * out.subtree_builder.total_mm2 + out.upper_builder.total_mm2;
    return out;
}

}  // namespace bvh::cost
