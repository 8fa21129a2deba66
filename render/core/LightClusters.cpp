#include "render/core/LightClusters.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace penumbra {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kDepthMargin = 1e-3; // slices grow by 0.1% of their depth either way
// The shader's sphere test: ranges grow by 0.1%, far past the float rounding of its squared
// distance (a few 1e-7), so a light it skips is beyond its range in incidence()'s own
// arithmetic too.
constexpr double kSphereMargin = 1e-3;

} // namespace

bool LightClusters::supports(const FrameContext& frame) {
    const glm::dmat4& p = frame.projection;
    // w = -z and no x/y terms from other axes: a glTF perspective camera (off-centre allowed).
    return p[2][3] == -1.0 && p[3][3] == 0.0 && p[0][3] == 0.0 && p[1][3] == 0.0 &&
           p[1][0] == 0.0 && p[3][0] == 0.0 && p[0][1] == 0.0 && p[3][1] == 0.0 && p[0][0] != 0.0 &&
           p[1][1] != 0.0 && frame.width > 0 && frame.height > 0 && frame.nearPlane > 0.0;
}

void LightClusters::build(const FrameContext& frame, std::span<const Light> lights) {
    mWidth = frame.width;
    mHeight = frame.height;
    mTileSize = glm::ivec2((mWidth + kTilesX - 1) / kTilesX, (mHeight + kTilesY - 1) / kTilesY);
    mNear = frame.nearPlane;
    const double far = std::max(frame.farPlane, 2.0 * mNear);
    mSliceScale = double(kSlices) / std::log(far / mNear);
    mView = frame.view * frame.fromCameraRelative();
    mForward = -glm::dvec3(mView[0][2], mView[1][2], mView[2][2]);
    mSx = frame.projection[0][0];
    mOx = frame.projection[2][0];
    mSy = frame.projection[1][1];
    mOy = frame.projection[2][1];
    // The edge tiles end a pixel past the screen too: no fragment lies beyond it, and an open
    // edge tile's cell would take every light on that side (the walls beside a street camera).
    for (int i = 0; i < kTilesX; ++i) {
        mColumnLow[i] = 2.0 * double(i * mTileSize.x - 1) / mWidth - 1.0;
        mColumnHigh[i] = 2.0 * double((i + 1) * mTileSize.x + 1) / mWidth - 1.0;
    }
    for (int i = 0; i < kTilesY; ++i) {
        mRowLow[i] = 2.0 * double(i * mTileSize.y - 1) / mHeight - 1.0;
        mRowHigh[i] = 2.0 * double((i + 1) * mTileSize.y + 1) / mHeight - 1.0;
    }

    // Each cell's view-space box: view x = d (ndc + ox) / sx at depth d = -z (y alike), over
    // the slice's depths and the tile's grown NDC bounds.
    for (int z = 0; z < kSlices; ++z) {
        const double low = z == 0 ? 0.0 : mNear * std::exp(z / mSliceScale) * (1.0 - kDepthMargin);
        const double high = z == kSlices - 1
                                ? kInfinity
                                : mNear * std::exp((z + 1) / mSliceScale) * (1.0 + kDepthMargin);
        mSliceLow[z] = low;
        mSliceHigh[z] = high;
        for (int x = 0; x < kTilesX; ++x)
            mCellX[z * kTilesX + x] =
                scaledRange((mColumnLow[x] + mOx) / mSx, (mColumnHigh[x] + mOx) / mSx, low, high);
        for (int y = 0; y < kTilesY; ++y)
            mCellY[z * kTilesY + y] =
                scaledRange((mRowLow[y] + mOy) / mSy, (mRowHigh[y] + mOy) / mSy, low, high);
    }

    // Each ranged light's reach; a light that reaches every cluster (or has no range) goes to
    // the unranged list instead, listed once rather than in every cluster.
    mReach.resize(lights.size());
    mSpheres.resize(lights.size());
    mGlobalCount = 0;
    for (size_t i = 0; i < lights.size(); ++i) {
        const Light& light = lights[i];
        Reach& reach = mReach[i];
        reach = Reach{};
        // (A squared range past float's reach is never skipped, as an unranged light.)
        const double grownRange = light.range * (1.0 + kSphereMargin);
        const double grownRange2 = grownRange * grownRange;
        const bool skippable =
            light.range > 0.0 && grownRange2 <= double(std::numeric_limits<float>::max());
        mSpheres[i] = glm::vec4(glm::vec3(light.position), skippable ? float(grownRange2) : -1.0f);
        if (!(light.range > 0.0)) {
            reach.global = true;
            ++mGlobalCount;
            continue;
        }
        reach.centre = glm::dvec3(mView * glm::dvec4(light.position, 1.0));
        // Grown past the shader's float rounding of the distance and the light's position.
        reach.radius = light.range * (1.0 + 1e-4) + 1e-5 * glm::length(light.position);
        reach.z = slices(-reach.centre.z, reach.radius);
        if (reach.z.first > reach.z.last)
            continue;
        reach.x = columns(reach.centre, reach.radius);
        reach.y = rows(reach.centre, reach.radius);
        const bool spansEverything = reach.z.first == 0 && reach.z.last == kSlices - 1 &&
                                     reach.x.first == 0 && reach.x.last == kTilesX - 1 &&
                                     reach.y.first == 0 && reach.y.last == kTilesY - 1;
        int reached = 0;
        if (spansEverything)
            forEachCluster(reach, [&](int) { ++reached; });
        if (reached == kClusterCount) {
            reach = Reach{};
            reach.global = true;
            ++mGlobalCount;
        }
    }
    // Header and the unranged lights, in light order.
    mData.assign(size_t(globalOffset()) + mGlobalCount, 0u);
    uint32_t global = globalOffset();
    for (size_t i = 0; i < mReach.size(); ++i) {
        if (mReach[i].global)
            mData[global++] = uint32_t(i);
    }
    for (const Reach& reach : mReach)
        forEachCluster(reach, [&](int cluster) { ++mData[2 * size_t(cluster) + 1]; });
    uint32_t offset = globalOffset() + mGlobalCount;
    for (int cluster = 0; cluster < kClusterCount; ++cluster) {
        mData[2 * size_t(cluster)] = offset;
        offset += mData[2 * size_t(cluster) + 1];
        mData[2 * size_t(cluster) + 1] = 0; // refilled below, in light order
    }
    mData.resize(offset);
    for (size_t i = 0; i < mReach.size(); ++i) {
        forEachCluster(mReach[i], [&](int cluster) {
            uint32_t& count = mData[2 * size_t(cluster) + 1];
            mData[mData[2 * size_t(cluster)] + count++] = uint32_t(i);
        });
    }
}

// The range of a * d over a between a0 and a1 (either order, may be infinite) and d in
// [dLow, dHigh] (0 <= dLow, dHigh may be infinite): a bilinear function, so its extremes are
// at the corners; a product with a 0 factor is 0 (the cell's extent at the eye).
LightClusters::Interval LightClusters::scaledRange(double a0, double a1, double dLow,
                                                   double dHigh) {
    auto product = [](double a, double d) { return a == 0.0 || d == 0.0 ? 0.0 : a * d; };
    const double corners[4] = {product(a0, dLow), product(a0, dHigh), product(a1, dLow),
                               product(a1, dHigh)};
    return {*std::min_element(corners, corners + 4), *std::max_element(corners, corners + 4)};
}

// A sphere in front of the eye reaches NDC x >= n where sx x + (ox + n) z >= 0 somewhere in it,
// i.e. where that plane's signed distance of the centre exceeds -radius (and likewise <= n).
// A sphere that reaches the eye's plane projects without bound: every column.
LightClusters::Span LightClusters::columns(const glm::dvec3& c, double radius) const {
    if (c.z + radius >= 0.0)
        return {0, kTilesX - 1};
    auto reachesAbove = [&](double n) {
        return mSx * c.x + (mOx + n) * c.z + radius * std::hypot(mSx, mOx + n) >= 0.0;
    };
    auto reachesBelow = [&](double n) {
        return mSx * c.x + (mOx + n) * c.z - radius * std::hypot(mSx, mOx + n) <= 0.0;
    };
    Span span{kTilesX, -1};
    for (int i = 0; i < kTilesX; ++i) {
        if (reachesAbove(mColumnLow[i]) && reachesBelow(mColumnHigh[i])) {
            span.first = std::min(span.first, i);
            span.last = i;
        }
    }
    return span;
}

LightClusters::Span LightClusters::rows(const glm::dvec3& c, double radius) const {
    if (c.z + radius >= 0.0)
        return {0, kTilesY - 1};
    auto reachesAbove = [&](double n) {
        return mSy * c.y + (mOy + n) * c.z + radius * std::hypot(mSy, mOy + n) >= 0.0;
    };
    auto reachesBelow = [&](double n) {
        return mSy * c.y + (mOy + n) * c.z - radius * std::hypot(mSy, mOy + n) <= 0.0;
    };
    Span span{kTilesY, -1};
    for (int i = 0; i < kTilesY; ++i) {
        if (reachesAbove(mRowLow[i]) && reachesBelow(mRowHigh[i])) {
            span.first = std::min(span.first, i);
            span.last = i;
        }
    }
    return span;
}

LightClusters::Span LightClusters::slices(double depth, double radius) const {
    if (depth + radius <= 0.0)
        return {}; // wholly behind the eye
    return {sliceOf((depth - radius) * (1.0 - kDepthMargin)),
            sliceOf((depth + radius) * (1.0 + kDepthMargin))};
}

int LightClusters::sliceOf(double depth) const {
    if (!(depth > 0.0))
        return 0;
    const double slice = std::floor(std::log(depth / mNear) * mSliceScale);
    return int(std::clamp(slice, 0.0, double(kSlices - 1)));
}

int LightClusters::clusterAt(glm::dvec2 pixel, double depth) const {
    const int x = std::clamp(int(std::floor(pixel.x)) / mTileSize.x, 0, kTilesX - 1);
    const int y = std::clamp(int(std::floor(pixel.y)) / mTileSize.y, 0, kTilesY - 1);
    return (sliceOf(depth) * kTilesY + y) * kTilesX + x;
}

std::span<const uint32_t> LightClusters::globalLights() const {
    return {mData.data() + globalOffset(), mGlobalCount};
}

std::span<const uint32_t> LightClusters::clusterLights(int cluster) const {
    const uint32_t first = mData[2 * size_t(cluster)];
    return {mData.data() + first, mData[2 * size_t(cluster) + 1]};
}

} // namespace penumbra
