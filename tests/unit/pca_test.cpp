#include <gtest/gtest.h>

#include "engine/pca.hpp"

namespace analogies {
namespace {

TEST(Pca, AllComponentsReconstructExactly) {
    cv::Mat data(500, 12, CV_32F);
    cv::RNG rng(11);
    rng.fill(data, cv::RNG::NORMAL, 5.0, 3.0);
    const PcaProjection pca(data, 12);
    EXPECT_EQ(pca.outputDims(), 12);
    const cv::Mat back = pca.backProjectRows(pca.projectRows(data));
    EXPECT_LT(cv::norm(back, data, cv::NORM_INF), 1e-3);
}

TEST(Pca, DataInAThreeDimensionalSubspaceNeedsThreeComponents) {
    cv::Mat coefficients(400, 3, CV_32F), basis(3, 20, CV_32F);
    cv::RNG rng(5);
    rng.fill(coefficients, cv::RNG::NORMAL, 0.0, 10.0);
    rng.fill(basis, cv::RNG::UNIFORM, -1.0, 1.0);
    cv::Mat data = coefficients * basis + 50.0;
    const PcaProjection three(data, 3), two(data, 2);
    EXPECT_LT(cv::norm(three.backProjectRows(three.projectRows(data)), data, cv::NORM_INF), 1e-2);
    EXPECT_GT(cv::norm(two.backProjectRows(two.projectRows(data)), data, cv::NORM_INF), 1.0);
}

TEST(Pca, ProjectingOneVectorMatchesProjectingRows) {
    cv::Mat data(300, 8, CV_32F);
    cv::RNG rng(2);
    rng.fill(data, cv::RNG::UNIFORM, 0.0, 1.0);
    const PcaProjection pca(data, 4);
    const cv::Mat rows = pca.projectRows(data);
    std::vector<float> one(4);
    pca.project(data.ptr<float>(17), one.data());
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(one[k], rows.at<float>(17, k));
}

}  // namespace
}  // namespace analogies
