// Software baseline for the simulator-speed benchmark (issue 4): Embree's
// binned-SAH BVH builder (rtcBuildBVH, RTC_BUILD_QUALITY_MEDIUM = binned SAH,
// binary nodes, leaves of at most 4) on one thread, over the same primitive
// AABBs the model builds from. Prints "embree_seconds <best of REPEATS>" and the
// tree's node count. Usage: bench_embree SCENE [REPEATS]
#include "core/prim_ref.h"
#include "scenes/builtin_scenes.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace bvh;

namespace {

struct Node {
    float bounds[2][6];
    void* child[2];
};
struct Leaf {
    unsigned count;
    unsigned ids[4];
};
std::atomic<size_t> g_nodes{0};

void* create_node(RTCThreadLocalAllocator alloc, unsigned int, void*) {
    ++g_nodes;
    return rtcThreadLocalAlloc(alloc, sizeof(Node), 16);
}
void set_children(void* node, void** children, unsigned int n, void*) {
    for (unsigned i = 0; i < n; ++i) static_cast<Node*>(node)->child[i] = children[i];
}
void set_bounds(void* node, const RTCBounds** b, unsigned int n, void*) {
    for (unsigned i = 0; i < n; ++i) {
        float* o = static_cast<Node*>(node)->bounds[i];
        o[0] = b[i]->lower_x, o[1] = b[i]->lower_y, o[2] = b[i]->lower_z;
        o[3] = b[i]->upper_x, o[4] = b[i]->upper_y, o[5] = b[i]->upper_z;
    }
}
void* create_leaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t n, void*) {
    ++g_nodes;
    Leaf* l = static_cast<Leaf*>(rtcThreadLocalAlloc(alloc, sizeof(Leaf), 16));
    l->count = static_cast<unsigned>(n);
    for (size_t i = 0; i < n && i < 4; ++i) l->ids[i] = prims[i].primID;
    return l;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: bench_embree SCENE [REPEATS]\n");
        return 1;
    }
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
    const scenes::Scene s = scenes::load_scene(argv[1]);
    const auto refs = core::make_prim_refs(s.vertices, s.indices);
    std::vector<RTCBuildPrimitive> prims(refs.size());
    RTCDevice device = rtcNewDevice("threads=1");
    double best = 1e300;
    for (int r = 0; r < repeats; ++r) {
        for (size_t i = 0; i < refs.size(); ++i) {
            const auto& b = refs[i].box;
            prims[i] = RTCBuildPrimitive{b.lo.x, b.lo.y, b.lo.z, 0, b.hi.x, b.hi.y, b.hi.z, refs[i].id};
        }
        RTCBVH bvh = rtcNewBVH(device);
        RTCBuildArguments a = rtcDefaultBuildArguments();
        a.buildQuality = RTC_BUILD_QUALITY_MEDIUM;
        a.maxBranchingFactor = 2;
        a.maxLeafSize = 4;
        a.bvh = bvh;
        a.primitives = prims.data();
        a.primitiveCount = prims.size();
        a.primitiveArrayCapacity = prims.size();
        a.createNode = create_node;
        a.setNodeChildren = set_children;
        a.setNodeBounds = set_bounds;
        a.createLeaf = create_leaf;
        g_nodes = 0;
        const auto t0 = std::chrono::steady_clock::now();
        rtcBuildBVH(&a);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        rtcReleaseBVH(bvh);
    }
    rtcReleaseDevice(device);
    std::printf("embree_seconds %.6f\nembree_nodes %zu\ntriangles %zu\n", best, g_nodes.load(), refs.size());
    return 0;
}
