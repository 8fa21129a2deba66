#include "CityLightLists.h"

#include "render/benchmark/BenchmarkScenes.h"
#include "render/benchmark/ResultTable.h"
#include "render/core/RenderSettings.h"
#include "render/reference/LightListCoverage.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace penumbra::bench {

int runCityLightLists(const BenchOptions& options) {
    std::error_code ec;
    std::filesystem::create_directories(options.output, ec);
    if (ec) {
        std::cerr << "penumbra-bench: cannot create " << options.output.string() << ": "
                  << ec.message() << "\n";
        return 1;
    }
    ResultTable table({"lights", "pixels", "walked_mean", "reaching_mean", "walked_over_reaching",
                       "walked_p50", "walked_p90", "walked_p99", "walked_max", "reaching_max",
                       "missed"});
    for (size_t lights : {size_t(16), size_t(64), size_t(256), size_t(1024)}) {
        CitySceneOptions city;
        city.buildings = options.cityBuildings;
        city.lights = lights;
        city.aspect = double(options.width) / double(options.height);
        Scene scene = buildCityScene(city);
        const CameraView camera = CameraView::fromNode(scene, scene.cameraNodes().front());
        const FrameContext frame = makeFrame(scene, camera, options.width, options.height,
                                             RenderSettings{}.depth.reversedZ);
        const auto clusterLights = frameClusterLights(scene, frame);
        LightClusters clusters;
        clusters.build(frame, clusterLights);
        const SurfacePoints points =
            traceSurfacePoints(scene, camera, options.width, options.height);
        const LightListCoverage c = measureLightLists(clusters, frame, points, clusterLights);
        table.addRow({std::to_string(lights), std::to_string(c.pixels),
                      formatNumber(c.meanWalked, 2), formatNumber(c.meanReaching, 2),
                      formatNumber(c.meanWalked / std::max(c.meanReaching, 1e-9), 2),
                      std::to_string(c.walkedP50), std::to_string(c.walkedP90),
                      std::to_string(c.walkedP99), std::to_string(c.maxWalked),
                      std::to_string(c.maxReaching), std::to_string(c.missed)});
    }
    std::ostringstream markdown;
    markdown << "#### Light lists per fragment (" << options.cityBuildings << " buildings, "
             << options.width << "x" << options.height
             << "; walked: the cluster's list and the unranged lights, the sun included; "
                "reaching: the unranged lights and the ranged ones whose sphere holds the "
                "fragment)\n\n";
    table.writeMarkdown(markdown);
    std::cout << markdown.str();
    std::ofstream file(options.output / "city-light-lists.md");
    file << markdown.str();
    if (!file) {
        std::cerr << "penumbra-bench: cannot write " << (options.output / "city-light-lists.md")
                  << "\n";
        return 1;
    }
    return 0;
}

} // namespace penumbra::bench
