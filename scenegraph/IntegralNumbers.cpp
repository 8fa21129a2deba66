#include "IntegralNumbers.h"

#include <cmath>
#include <cstdint>

namespace penumbra {

void integralFloatsToIntegers(nlohmann::json& doc) {
    if (doc.is_number_float()) {
        const double v = doc.get<double>();
        constexpr double kLargestExact = 9007199254740992.0; // 2^53
        if (std::isfinite(v) && v == std::trunc(v) && std::abs(v) <= kLargestExact &&
            !(v == 0.0 && std::signbit(v))) {
            if (v >= 0.0)
                doc = uint64_t(v);
            else
                doc = int64_t(v);
        }
    } else if (doc.is_array()) {
        for (auto& element : doc)
            integralFloatsToIntegers(element);
    } else if (doc.is_object()) {
        for (auto it = doc.begin(); it != doc.end(); ++it)
            if (it.key() != "extras")
                integralFloatsToIntegers(it.value());
    }
}

} // namespace penumbra
