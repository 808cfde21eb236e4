#include <ompl_mgs/InputError.h>
#include <ompl_mgs/view/PlanView.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "ViewerAssets.h"

namespace ompl_mgs
{
    namespace
    {
        /// The vendored three.js release (third_party/three/README.md), for the page's licence comment.
        constexpr const char* THREE_VERSION = "170";

        std::string htmlEscaped(const std::string& text)
        {
            std::string out;
            for (const char c : text)
            {
                switch (c)
                {
                    case '<':
                        out += "&lt;";
                        break;
                    case '>':
                        out += "&gt;";
                        break;
                    case '&':
                        out += "&amp;";
                        break;
                    case '"':
                        out += "&quot;";
                        break;
                    default:
                        out += c;
                }
            }
            return out;
        }

    }  // namespace

    std::string planViewHtml(const PlanViewData& view)
    {
        const ViewerAssets& assets = viewerAssets();
        const std::string scene = view.scene.substr(view.scene.find_last_of('/') + 1);
        // An HTML comment ends at "--": the licence text has none, but make sure.
        std::string licence(assets.threeLicense);
        for (std::size_t at = licence.find("--"); at != std::string::npos; at = licence.find("--", at))
            licence.replace(at, 2, "- ");
        const std::string title = htmlEscaped(view.planner + " on " + (scene.empty() ? "(no scene)" : scene) +
                                              " - ompl_mgs plan view");
        const std::string json = view.toJson();
        const std::vector<std::pair<std::string, std::string_view>> parts = {
            {"TITLE", title},
            {"THREE_VERSION", THREE_VERSION},
            {"THREE_LICENSE", licence},
            {"THREE_MODULE", assets.threeModule},
            {"ORBIT_CONTROLS", assets.orbitControls},
            {"PLAN_DATA", json},
            {"VIEWER_SCRIPT", assets.viewerScript}};
        // Every placeholder is found in the template first and replaced from the back, so that no inserted
        // text is searched.
        const std::string_view page(assets.htmlTemplate);
        std::vector<std::pair<std::size_t, std::size_t>> found;  // (position in page, part)
        for (std::size_t i = 0; i < parts.size(); ++i)
        {
            const std::string token = "@@" + parts[i].first + "@@";
            const std::size_t at = page.find(token);
            if (at == std::string_view::npos || page.find(token, at + 1) != std::string_view::npos)
                throw std::logic_error("plan view template: expected one " + token);
            found.emplace_back(at, i);
        }
        std::sort(found.begin(), found.end());
        std::string out;
        std::size_t copied = 0;
        for (const auto& [at, i] : found)
        {
            out.append(page.substr(copied, at - copied));
            out.append(parts[i].second);
            copied = at + parts[i].first.size() + 4;
        }
        out.append(page.substr(copied));
        return out;
    }

    void writePlanViewPage(const std::string& file, const PlanViewData& view)
    {
        const std::string page = planViewHtml(view);
        std::ofstream out(file, std::ios::binary);
        if (!out)
            throw InputError(file, "cannot write the plan view (--view)");
        out.write(page.data(), static_cast<std::streamsize>(page.size()));
        if (!out)
            throw InputError(file, "cannot write the plan view (--view)");
    }
}  // namespace ompl_mgs
