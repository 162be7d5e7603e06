// Large buffers of a style model (its projected source vectors and ANN leaves, MiB each) on transparent
// huge pages where the system offers them. First touching 4 KiB pages costs one page fault each,
// and on the development machine's VM those faults were half the time of building a style.
#pragma once
#include <opencv2/core.hpp>

namespace analogies {

// A CV_* matrix of rows x cols whose storage, from 2 MiB up, starts on a 2 MiB boundary and is
// marked for huge pages; smaller ones are plain cv::Mat storage. It is a cv::Mat like any other.
cv::Mat hugePageMat(int rows, int cols, int type);

}  // namespace analogies
