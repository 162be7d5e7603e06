#include <gtest/gtest.h>

#include <cstdint>

#include "engine/huge_pages.hpp"

namespace analogies {
namespace {

constexpr uintptr_t kHugePage = uintptr_t{2} << 20;

TEST(HugePages, LargeMatsStartOnAHugePageAndBehaveAsMats) {
    cv::Mat m = hugePageMat(175200, 55, CV_32F);  // the finest source vectors of a 480x365 style
    ASSERT_EQ(m.size(), cv::Size(55, 175200));
    ASSERT_EQ(m.type(), CV_32F);
    EXPECT_TRUE(m.isContinuous());
    EXPECT_EQ(reinterpret_cast<uintptr_t>(m.data) % kHugePage, 0u);
    cv::randu(m, 0.0f, 1.0f);
    const cv::Mat copy = m.clone();
    cv::Mat shared = m;  // a second header on the same storage, freed once by the last one
    m.release();
    EXPECT_EQ(cv::norm(shared, copy, cv::NORM_INF), 0.0);
}

TEST(HugePages, SmallMatsKeepOrdinaryStorage) {
    const cv::Mat m = hugePageMat(10, 10, CV_32F);
    EXPECT_EQ(m.size(), cv::Size(10, 10));
    EXPECT_EQ(m.allocator, nullptr);
}

}  // namespace
}  // namespace analogies
