#pragma once
// The files a plan view page is made of, compiled into the library (src/view/embed_assets.cmake).
// Internal to the view module.

#include <string_view>

namespace ompl_mgs
{
    struct ViewerAssets
    {
        std::string_view htmlTemplate;   ///< src/view/web/viewer.html, with @@NAME@@ placeholders
        std::string_view viewerScript;   ///< src/view/web/viewer.js
        std::string_view threeModule;    ///< third_party/three/three.module.min.js
        std::string_view orbitControls;  ///< third_party/three/OrbitControls.js
        std::string_view threeLicense;   ///< third_party/three/LICENSE
    };

    const ViewerAssets& viewerAssets();
}  // namespace ompl_mgs
