// The bytes behind a DRAM channel (memory/backing_store.h): zeros until
// written, writes read back across page boundaries, the touched 64 KiB pages
// counted once each, and a size the host cannot map refused by name.
#include "memory/backing_store.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

using bvh::mem::BackingStore;

TEST(BackingStore, NeverWrittenBytesReadAsZeros) {
    BackingStore s(uint64_t(8) << 30, "chan");  // 8 GiB reserved, none of it touched
    std::vector<uint8_t> got(300, 0xaa);
    s.read((uint64_t(7) << 30) + 5, got.data(), got.size());
    for (uint8_t b : got) ASSERT_EQ(b, 0);
    EXPECT_EQ(s.pages_touched(), 0u);
}

TEST(BackingStore, AWriteAcrossPagesReadsBackAndCountsEachPageOnce) {
    BackingStore s(1 << 20, "chan");
    std::vector<uint8_t> data(2 * BackingStore::kPageBytes);
    std::iota(data.begin(), data.end(), uint8_t(1));
    const uint64_t at = BackingStore::kPageBytes - 7;  // pages 0, 1 and 2
    s.write(at, data.data(), data.size());
    EXPECT_EQ(s.pages_touched(), 3u);
    s.write(at + 100, data.data(), 10);  // page 1 again
    EXPECT_EQ(s.pages_touched(), 3u);
    std::vector<uint8_t> back(data.size());
    s.read(at, back.data(), back.size());
    EXPECT_EQ(back[0], data[0]);
    EXPECT_EQ(back[99], data[99]);
    EXPECT_EQ(back[100], data[0]);  // the second write over the first
    EXPECT_EQ(back.back(), data.back());
    uint8_t before = 0xff;
    s.read(at - 1, &before, 1);
    EXPECT_EQ(before, 0);
}

TEST(BackingStore, ASizeTheHostCannotMapIsRefusedByName) {
    try {
        BackingStore s(uint64_t(1) << 62, "platform.dram_3");  // beyond x86-64's 47-bit user space
        FAIL() << "mapped 4 EiB";
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("platform.dram_3"), std::string::npos) << m;
        EXPECT_NE(m.find("dram.size_bytes"), std::string::npos) << m;
    }
}
