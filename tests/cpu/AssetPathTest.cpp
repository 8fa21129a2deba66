// Which URIs the loader may read.

#include "scenegraph/AssetPath.h"

#include <doctest/doctest.h>

using namespace penumbra;

TEST_CASE("relative URIs inside the folder are allowed, escapes are refused") {
    CHECK(uriRefusal("model.bin") == "");
    CHECK(uriRefusal("textures/a.png") == "");
    CHECK(uriRefusal("a/../b.png") == "");
    CHECK(uriRefusal("Box%20With%20Spaces.bin") == "");
    CHECK(uriRefusal("data:application/octet-stream;base64,AAAA") == "");
    CHECK(uriRefusal("../x.bin") == "'..' climbs out of the asset folder");
    CHECK(uriRefusal("a/../../x.bin") == "'..' climbs out of the asset folder");
    CHECK(uriRefusal("%2e%2e/x.bin") == "'..' climbs out of the asset folder");
    CHECK(uriRefusal("..\\x.bin") == "'..' climbs out of the asset folder");
    CHECK(uriRefusal("/etc/passwd") == "absolute paths are not allowed");
    CHECK(uriRefusal("%2Fetc/passwd") == "absolute paths are not allowed");
    CHECK(uriRefusal("file:///etc/passwd") ==
          "URI scheme 'file:' is not allowed (only relative paths and data: URIs)");
    CHECK(uriRefusal("http://example.com/a.bin").rfind("URI scheme 'http:'", 0) == 0);
    CHECK(uriRefusal("C:/Windows/x.bin").rfind("URI scheme 'C:'", 0) == 0);
    CHECK(uriRefusal("") == "empty URI");
}

TEST_CASE("percent decoding") {
    CHECK(percentDecode("Box%20With%20Spaces.bin") == "Box With Spaces.bin");
    CHECK(percentDecode("100%") == "100%");
    CHECK(percentDecode("%zz") == "%zz");
}
