#pragma once
// Clustered light lists (Olsson, Billeter and Assarsson, "Clustered deferred and forward
// shading", 2012): the view frustum is cut into kTilesX x kTilesY screen tiles and kSlices depth
// slices (exponentially spaced between the frame's near and far planes; the first slice reaches
// down to the eye, the last one to infinity), and each cluster lists the ranged point and spot
// lights whose range sphere may reach it. The main pass's fragment loops over its cluster's list
// and over the lights without a range (directional, or an infinite range), which are listed
// once (with the ranged lights whose sphere reaches every cluster). Pure math (no GL); the CPU
// builds the lists each frame (lights are few hundred).
//
// Assignment is conservative: a cluster gets a light when the sphere (grown by 1e-4 of its
// radius) touches the view-space box of the cluster's cell (its eight corners' bounds), with
// the tiles grown by one pixel and the slices by 0.1% of their depth, so float rounding in the
// shader's cluster lookup or range test never loses a light. The box is much tighter than
// testing the cell's six planes one by one, which passes a sphere that reaches a tile's side
// planes at one depth and a slice's depth planes at another (street lamps seen along a street:
// 20.6 lights walked per fragment against 2.45 reaching with the planes on 16 x 9 x 24
// clusters, docs/performance.md). Both lists are in light order, and the shader merges them,
// so it adds the same terms in the same order as the loop over every light (lights out of range
// add exactly nothing there).
//
// Layout of data() (the shader's `clusterData[]`, uint): per cluster (index
// (slice * kTilesY + tileY) * kTilesX + tileX) its first index and count into data(); then the
// unranged lights' indices (globalOffset(), globalCount()); then the per-cluster lists.
// A light is in the unranged list or in cluster lists, never in both.

#include "render/core/FrameContext.h"

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace penumbra {

class LightClusters {
public:
    static constexpr int kTilesX = 16, kTilesY = 9, kSlices = 48;
    static constexpr int kClusterCount = kTilesX * kTilesY * kSlices;

    // One light of the main pass's array: position camera-relative (as the shader sees it),
    // range > 0 for a ranged point or spot light, else 0 (lit everywhere: directional lights and
    // infinite ranges).
    struct Light {
        glm::dvec3 position{0.0};
        double range = 0.0;
    };

    // False (and nothing built) unless the frame's projection is a perspective one without skew
    // (glTF cameras): the tiles are then planes through the eye. Orthographic frames keep the
    // loop over every light.
    static bool supports(const FrameContext& frame);

    // Builds the lists for `lights` (indexed as the main pass's light array). Requires
    // supports(frame). Storage is reused: a steady frame allocates nothing.
    void build(const FrameContext& frame, std::span<const Light> lights);

    const std::vector<uint32_t>& data() const { return mData; }
    // Per light (the shader's `lightSpheres[]`, vec4): its position as the shader sees it (the
    // float of Light::position) and, for a ranged light, the square of its range grown by
    // 0.1%, else -1. The shader skips a listed light whose sphere does not hold the fragment
    // before it reads the 192-byte light: there the range window makes its term exactly 0.
    const std::vector<glm::vec4>& spheres() const { return mSpheres; }
    uint32_t globalOffset() const { return uint32_t(2 * kClusterCount); }
    uint32_t globalCount() const { return mGlobalCount; }
    // The shader's lookup inputs: tile size in pixels, 1 / first slice depth and slices per
    // unit of log depth (slice = floor(log(depth * invNear) * scale)).
    glm::ivec2 tileSize() const { return mTileSize; }
    glm::vec2 depthScale() const { return glm::vec2(float(1.0 / mNear), float(mSliceScale)); }
    // The view axis in camera-relative world space: depth = dot(position, viewForward).
    glm::dvec3 viewForward() const { return mForward; }

    // The cluster phong.frag picks for a fragment at `pixel` (window coordinates, y up, as
    // gl_FragCoord) and view depth `depth` (the same formula, in double).
    int clusterAt(glm::dvec2 pixel, double depth) const;
    // The lights of one cluster, ranged ones only (into data()), and the unranged list.
    std::span<const uint32_t> clusterLights(int cluster) const;
    std::span<const uint32_t> globalLights() const;

private:
    // Which tiles or slices a sphere may reach: [first, last], empty when first > last.
    struct Span {
        int first = 0, last = -1;
    };
    struct Interval {
        double low = 0.0, high = 0.0;
    };
    // A ranged light's sphere in view space (grown by the margins) and the tiles and slices its
    // planes may reach.
    struct Reach {
        glm::dvec3 centre{0.0};
        double radius = 0.0;
        Span x, y, z;
        bool global = false; // in the unranged list
    };
    Span columns(const glm::dvec3& centre, double radius) const;
    Span rows(const glm::dvec3& centre, double radius) const;
    Span slices(double depth, double radius) const;
    int sliceOf(double depth) const;
    static Interval scaledRange(double a0, double a1, double dLow, double dHigh);
    // Calls f(cluster) for every cluster of the reach's spans whose cell's view-space box the
    // reach's sphere touches; rows and slices it misses are skipped whole (the squared
    // distances only add up).
    template <class F>
    void forEachCluster(const Reach& reach, F&& f) const {
        const double r2 = reach.radius * reach.radius;
        for (int z = reach.z.first; z <= reach.z.last; ++z) {
            const double dz = outside(-reach.centre.z, mSliceLow[z], mSliceHigh[z]);
            if (dz * dz > r2)
                continue;
            for (int y = reach.y.first; y <= reach.y.last; ++y) {
                const Interval& cy = mCellY[z * kTilesY + y];
                const double dy = outside(reach.centre.y, cy.low, cy.high);
                const double dyz = dy * dy + dz * dz;
                if (dyz > r2)
                    continue;
                for (int x = reach.x.first; x <= reach.x.last; ++x) {
                    const Interval& cx = mCellX[z * kTilesX + x];
                    const double dx = outside(reach.centre.x, cx.low, cx.high);
                    if (dx * dx + dyz <= r2)
                        f((z * kTilesY + y) * kTilesX + x);
                }
            }
        }
    }
    // How far `v` lies outside [low, high] (0 inside).
    static double outside(double v, double low, double high) {
        return std::max({low - v, 0.0, v - high});
    }

    int mWidth = 1, mHeight = 1;
    glm::ivec2 mTileSize{1};
    double mNear = 1.0, mSliceScale = 1.0;
    glm::dvec3 mForward{0.0, 0.0, -1.0};
    glm::dmat4 mView{1.0}; // camera-relative world -> view (rotation only)
    // Perspective terms: clip x = sx x + ox z, clip y = sy y + oy z, w = -z (view space).
    double mSx = 1.0, mOx = 0.0, mSy = 1.0, mOy = 0.0;
    // Tile boundaries in NDC, grown by a pixel: column i spans [mColumnLow[i], mColumnHigh[i]].
    double mColumnLow[kTilesX], mColumnHigh[kTilesX], mRowLow[kTilesY], mRowHigh[kTilesY];
    // The cells' view-space boxes (tiles grown by a pixel, slices by kDepthMargin): slice z
    // spans depths [mSliceLow[z], mSliceHigh[z]]; cell (x, y, z) view x mCellX[z * kTilesX + x]
    // and view y mCellY[z * kTilesY + y].
    double mSliceLow[kSlices], mSliceHigh[kSlices];
    Interval mCellX[kSlices * kTilesX], mCellY[kSlices * kTilesY];

    std::vector<Reach> mReach; // per light; empty spans for the unranged list's lights
    std::vector<uint32_t> mData;
    std::vector<glm::vec4> mSpheres;
    uint32_t mGlobalCount = 0;
};

} // namespace penumbra
