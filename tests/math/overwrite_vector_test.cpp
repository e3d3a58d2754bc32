// OverwriteVector (math/overwrite_allocator.h): default-insertion leaves the storage as it was,
// construction with arguments is the usual one, and large arrays start on a 2 MiB boundary.
#include <gtest/gtest.h>

#include <cstdint>

#include "camera/measurement_points.h"
#include "math/overwrite_allocator.h"

namespace quartet {
namespace {

TEST(OverwriteVector, ValuesGivenAreKeptThroughGrowth) {
  OverwriteVector<uint32_t> v(100, 7u);
  for (uint32_t x : v) EXPECT_EQ(x, 7u);
  v.push_back(9u);
  v.resize(5000, 3u);  // reallocates: the old elements are copied, the new ones get 3
  EXPECT_EQ(v[0], 7u);
  EXPECT_EQ(v[99], 7u);
  EXPECT_EQ(v[100], 9u);
  EXPECT_EQ(v[101], 3u);
  EXPECT_EQ(v[4999], 3u);
}

TEST(OverwriteVector, ResizeWritesNothing) {
  // What the camera pass relies on not to pay for: a value-initialising resize would zero these.
  OverwriteVector<uint32_t> v(1000, 0xdeadbeefu);
  const uint32_t* data = v.data();
  v.clear();
  v.resize(1000);
  ASSERT_EQ(v.data(), data);  // the same storage, capacity kept
  EXPECT_EQ(v[0], 0xdeadbeefu);
  EXPECT_EQ(v[999], 0xdeadbeefu);
}

TEST(OverwriteVector, LargeArraysStartOnALargePage) {
  OverwriteVector<MeasurementPoint> big(
      OverwriteAllocator<MeasurementPoint>::kLargePageThreshold / sizeof(MeasurementPoint) + 1);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(big.data()) % OverwriteAllocator<float>::kLargePage, 0u);
  OverwriteVector<MeasurementPoint> small(3);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(small.data()) % alignof(MeasurementPoint), 0u);
  big.assign(big.size(), MeasurementPoint{});
  EXPECT_EQ(big.back().alpha, 1.f);
}

}  // namespace
}  // namespace quartet
