// Reads what urdfdom does not give us: capsules and the collision geometry of every link, and checks numbers
// so that a bad value is reported with its joint and attribute rather than as a bare parser failure.

#include <console_bridge/console.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <ompl_mgs/InputError.h>
#include <ompl_mgs/Utf8.h>
#include <ompl_mgs/robot/MeshLoader.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "RobotModelData.h"

namespace pt = boost::property_tree;

namespace ompl_mgs
{
    void parseDoubles(const std::string& text, std::size_t n, double* out, const std::string& where)
    {
        const char* cursor = text.c_str();
        for (std::size_t i = 0; i < n; ++i)
        {
            char* end = nullptr;
            errno = 0;
            const double value = std::strtod(cursor, &end);
            if (end == cursor || errno == ERANGE)
                throw InputError(where, "expected " + std::to_string(n) + " numbers, got '" + text + "'");
            if (!std::isfinite(value))
                throw InputError(where, "value is not finite: '" + text + "'");
            out[i] = value;
            cursor = end;
        }
        while (*cursor == ' ' || *cursor == '\t' || *cursor == '\n' || *cursor == '\r')
            ++cursor;
        if (*cursor != '\0')
            throw InputError(where, "expected " + std::to_string(n) + " numbers, got '" + text + "'");
    }

    double parseDouble(const std::string& text, const std::string& where)
    {
        double value = 0;
        parseDoubles(text, 1, &value, where);
        return value;
    }

    namespace
    {
        const pt::ptree* attributes(const pt::ptree& element)
        {
            const auto it = element.find("<xmlattr>");
            return it == element.not_found() ? nullptr : &it->second;
        }

        bool hasAttribute(const pt::ptree& element, const std::string& name)
        {
            const pt::ptree* attrs = attributes(element);
            return attrs != nullptr && attrs->find(name) != attrs->not_found();
        }

        std::string attribute(const pt::ptree& element, const std::string& name, const std::string& where)
        {
            const pt::ptree* attrs = attributes(element);
            if (attrs == nullptr || attrs->find(name) == attrs->not_found())
                throw InputError(where, "missing attribute '" + name + "'");
            return attrs->find(name)->second.data();
        }

        double positiveAttribute(const pt::ptree& element, const std::string& name, const std::string& where)
        {
            const double value = parseDouble(attribute(element, name, where), where + " " + name);
            if (value <= 0)
                throw InputError(where + " " + name, "must be positive, got " + std::to_string(value));
            return value;
        }

        /// URDF <origin xyz rpy>: translation, then fixed-axis roll-pitch-yaw (R = Rz(y) Ry(p) Rx(r)).
        Eigen::Isometry3d readOrigin(const pt::ptree& parent, const std::string& where)
        {
            Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
            const auto it = parent.find("origin");
            if (it == parent.not_found())
                return origin;
            double xyz[3] = {0, 0, 0};
            double rpy[3] = {0, 0, 0};
            if (hasAttribute(it->second, "xyz"))
                parseDoubles(attribute(it->second, "xyz", where), 3, xyz, where + " origin xyz");
            if (hasAttribute(it->second, "rpy"))
                parseDoubles(attribute(it->second, "rpy", where), 3, rpy, where + " origin rpy");
            origin.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
            origin.linear() = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
            return origin;
        }

        std::string formatNumber(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }

        LinkGeometry readCollision(const pt::ptree& collision, const std::string& where,
                                   const PackageResolver& packages, const std::string& baseDir)
        {
            LinkGeometry result;
            result.origin = readOrigin(collision, where);
            const auto geometryIt = collision.find("geometry");
            if (geometryIt == collision.not_found())
                throw InputError(where, "missing <geometry>");
            for (const auto& [type, shape] : geometryIt->second)
            {
                if (type == "<xmlattr>" || type == "<xmlcomment>")
                    continue;
                const std::string shapeWhere = where + " <" + type + ">";
                if (type == "box")
                {
                    double size[3];
                    parseDoubles(attribute(shape, "size", shapeWhere), 3, size, shapeWhere + " size");
                    if (size[0] <= 0 || size[1] <= 0 || size[2] <= 0)
                        throw InputError(shapeWhere + " size", "must be positive");
                    result.geometry = std::make_shared<fcl::Boxd>(size[0], size[1], size[2]);
                    result.description = "box " + formatNumber(size[0]) + "x" + formatNumber(size[1]) + "x" +
                                         formatNumber(size[2]);
                }
                else if (type == "cylinder" || type == "capsule")
                {
                    const double radius = positiveAttribute(shape, "radius", shapeWhere);
                    const double length = positiveAttribute(shape, "length", shapeWhere);
                    if (type == "cylinder")
                        result.geometry = std::make_shared<fcl::Cylinderd>(radius, length);
                    else
                        result.geometry = std::make_shared<fcl::Capsuled>(radius, length);
                    result.description = type + " r=" + formatNumber(radius) + " l=" + formatNumber(length);
                }
                else if (type == "sphere")
                {
                    const double radius = positiveAttribute(shape, "radius", shapeWhere);
                    result.geometry = std::make_shared<fcl::Sphered>(radius);
                    result.description = "sphere r=" + formatNumber(radius);
                }
                else if (type == "mesh")
                {
                    const std::string filename = attribute(shape, "filename", shapeWhere);
                    Eigen::Vector3d scale(1, 1, 1);
                    if (hasAttribute(shape, "scale"))
                        parseDoubles(attribute(shape, "scale", shapeWhere), 3, scale.data(),
                                     shapeWhere + " scale");
                    const std::string path = packages.resolve(filename, baseDir, shapeWhere + " filename");
                    result.geometry = loadMesh(path, scale, shapeWhere + " '" + filename + "'");
                    result.description = "mesh " + filename;
                }
                else
                    throw InputError(shapeWhere, "unknown geometry type '" + type + "'");
                if (result.geometry)
                    break;
            }
            if (!result.geometry)
                throw InputError(where + " <geometry>", "no shape given");
            result.geometry->computeLocalAABB();
            return result;
        }

        constexpr std::size_t MAX_XML_DEPTH = 64;
        constexpr std::size_t MAX_LINKS = 1000;

        /// The deepest nesting of elements in xml, counted without parsing: tags (quoted attribute values
        /// skipped), not comments, CDATA, declarations or processing instructions.
        std::size_t xmlNestingDepth(const std::string& xml)
        {
            std::size_t depth = 0, deepest = 0;
            for (std::size_t i = xml.find('<'); i != std::string::npos; i = xml.find('<', i + 1))
            {
                const auto skipPast = [&](const char* end)
                {
                    return xml.find(end, i + 1);
                };
                if (xml.compare(i, 4, "<!--") == 0)
                    i = skipPast("-->");
                else if (xml.compare(i, 9, "<![CDATA[") == 0)
                    i = skipPast("]]>");
                else if (i + 1 < xml.size() && (xml[i + 1] == '?' || xml[i + 1] == '!'))
                    i = skipPast(">");
                else
                {
                    std::size_t j = i + 1;
                    char quote = 0;
                    for (; j < xml.size() && (quote != 0 || xml[j] != '>'); ++j)
                        if (quote != 0 && xml[j] == quote)
                            quote = 0;
                        else if (quote == 0 && (xml[j] == '"' || xml[j] == '\''))
                            quote = xml[j];
                    if (j >= xml.size())
                        break;
                    if (xml[i + 1] == '/')
                        depth = depth > 0 ? depth - 1 : 0;
                    else
                    {
                        deepest = std::max(deepest, depth + 1);
                        if (xml[j - 1] != '/')
                            ++depth;
                    }
                    i = j;
                }
                if (i == std::string::npos)
                    break;
            }
            return deepest;
        }

        const std::set<std::string>& jointTypes()
        {
            static const std::set<std::string> types{"revolute", "continuous", "prismatic",
                                                     "fixed",    "floating",   "planar"};
            return types;
        }

        /// Checks the numbers urdfdom would read, naming the joint and attribute. urdfdom ignores the axis of
        /// fixed and floating joints (franka_description gives its fixed flange joint a zero axis), so we do.
        void checkJointNumbers(const pt::ptree& joint, const std::string& type, const std::string& where)
        {
            readOrigin(joint, where);
            const auto axis = joint.find("axis");
            if (axis != joint.not_found() && type != "fixed" && type != "floating")
            {
                double xyz[3];
                parseDoubles(attribute(axis->second, "xyz", where + " <axis>"), 3, xyz, where + " axis xyz");
                if (xyz[0] == 0 && xyz[1] == 0 && xyz[2] == 0)
                    throw InputError(where + " axis xyz",
                                     "axis is zero (a " + type + " joint needs a direction)");
            }
            for (const char* elementName : {"limit", "mimic", "dynamics", "safety_controller", "calibration"})
            {
                const auto element = joint.find(elementName);
                if (element == joint.not_found())
                    continue;
                const pt::ptree* attrs = attributes(element->second);
                if (attrs == nullptr)
                    continue;
                for (const auto& [name, value] : *attrs)
                    if (name != "joint")
                        parseDouble(value.data(), where + " " + elementName + " " + name);
            }
        }

        /// A link's or joint's name: UTF-8 text without control characters, else urdfdom's XML parser reads
        /// it differently from ours (found by fuzz_robot) and the two models would not match.
        std::string name(const pt::ptree& element, const std::string& where)
        {
            const std::string text = attribute(element, "name", where);
            if (text.empty() || !isUtf8(text) ||
                std::any_of(text.begin(), text.end(),
                            [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
                throw InputError(where + " name",
                                 "a name must be non-empty UTF-8 text without control characters");
            return text;
        }

        /// Removes the children of element whose tag is one of tags.
        void eraseChildren(pt::ptree& element, const std::set<std::string>& tags)
        {
            for (auto it = element.begin(); it != element.end();)
                it = tags.count(it->first) != 0 ? element.erase(it) : std::next(it);
        }

        /// Collects what urdfdom reports through console_bridge while it parses, instead of printing it: the
        /// first error becomes part of our one-line message. console_bridge's handler is process-wide, so
        /// robots are loaded one at a time.
        class UrdfdomMessages : public console_bridge::OutputHandler
        {
          public:
            UrdfdomMessages() { console_bridge::useOutputHandler(this); }
            ~UrdfdomMessages() override { console_bridge::restorePreviousOutputHandler(); }
            UrdfdomMessages(const UrdfdomMessages&) = delete;
            UrdfdomMessages& operator=(const UrdfdomMessages&) = delete;

            void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
            {
                if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && firstError_.empty())
                    firstError_ = text;
            }
            const std::string& firstError() const { return firstError_; }

          private:
            std::string firstError_;
        };
    }  // namespace

    pt::ptree readRobotXml(const std::string& xml, const std::string& where)
    {
        // The XML parser and the tree it makes recurse once per nesting level: a hostile file nested
        // thousands deep would overflow the stack. URDF and SRDF nest about five deep.
        if (xmlNestingDepth(xml) > MAX_XML_DEPTH)
            throw InputError(where, "elements nested more than " + std::to_string(MAX_XML_DEPTH) + " deep");
        pt::ptree tree;
        try
        {
            std::istringstream in(xml);
            pt::read_xml(in, tree, pt::xml_parser::no_comments);
        }
        catch (const pt::xml_parser_error& e)
        {
            throw InputError(where + ":" + std::to_string(e.line()), "malformed XML: " + e.message());
        }
        if (tree.find("robot") == tree.not_found())
            throw InputError(where, "no <robot> element");
        return tree;
    }

    UrdfPreRead preReadUrdf(const std::string& urdfXml, const std::string& where,
                            const PackageResolver& packages, const std::string& baseDir)
    {
        pt::ptree tree = readRobotXml(urdfXml, where);
        pt::ptree& robot = tree.find("robot")->second;

        attribute(robot, "name", where + " <robot>");
        UrdfPreRead result;
        std::set<std::string> linkNames;
        std::set<std::string> jointNames;
        std::map<std::string, std::string> parentOfChild;             // child link -> joint
        std::map<std::string, std::string> parentLinkOf;              // child link -> parent link
        std::vector<std::pair<std::string, std::string>> jointLinks;  // (joint where, parent link) to check
        for (auto& [tag, element] : robot)
        {
            if (tag == "link")
            {
                // The kinematic tree is built recursively and keeps every link's path from the root.
                if (linkNames.size() == MAX_LINKS)
                    throw InputError(where, "more than " + std::to_string(MAX_LINKS) +
                                                " links (no robot we plan for has a tenth of that)");
                const std::string linkName = name(element, where + " <link>");
                const std::string linkWhere = where + ": link '" + linkName + "'";
                if (!linkNames.insert(linkName).second)
                    throw InputError(linkWhere, "link defined twice");
                std::vector<LinkGeometry>& shapes = result.geometry[linkName];
                int index = 0;
                for (const auto& [childTag, child] : element)
                    if (childTag == "collision")
                        shapes.push_back(readCollision(
                            child, linkWhere + " collision " + std::to_string(index++), packages, baseDir));
                // urdfdom gets the kinematics only: it rejects capsules, would load visual meshes for
                // nothing, and inertia is not ours to check.
                eraseChildren(element, {"collision", "visual", "inertial"});
            }
            else if (tag == "joint")
            {
                const std::string jointName = name(element, where + " <joint>");
                const std::string jointWhere = where + ": joint '" + jointName + "'";
                if (!jointNames.insert(jointName).second)
                    throw InputError(jointWhere, "joint defined twice");
                const std::string type = attribute(element, "type", jointWhere);
                if (jointTypes().count(type) == 0)
                    throw InputError(jointWhere + " type", "unknown joint type '" + type +
                                                               "' (revolute, continuous, prismatic, fixed, "
                                                               "floating, planar)");
                checkJointNumbers(element, type, jointWhere);
                if ((type == "revolute" || type == "prismatic") &&
                    element.find("limit") == element.not_found())
                    throw InputError(jointWhere,
                                     "a " + type + " joint needs <limit lower upper effort velocity>");
                const auto parent = element.find("parent");
                const auto child = element.find("child");
                if (parent == element.not_found() || child == element.not_found())
                    throw InputError(jointWhere, "needs <parent link> and <child link>");
                const std::string parentLink = attribute(parent->second, "link", jointWhere + " <parent>");
                const std::string childLink = attribute(child->second, "link", jointWhere + " <child>");
                if (!parentOfChild.emplace(childLink, jointName).second)
                    throw InputError(jointWhere, "link '" + childLink + "' already has parent joint '" +
                                                     parentOfChild[childLink] + "'");
                parentLinkOf[childLink] = parentLink;
                jointLinks.emplace_back(jointWhere + " <parent>", parentLink);
                jointLinks.emplace_back(jointWhere + " <child>", childLink);
                // Checked above and not used: urdfdom need not read them (it refuses, say, a safety
                // controller without k_velocity).
                eraseChildren(element, {"dynamics", "safety_controller", "calibration"});
                if (type == "fixed" || type == "floating")
                    eraseChildren(element, {"axis"});
            }
        }
        // Appearance, simulation and hardware descriptions (materials, Gazebo, transmissions) are not read.
        eraseChildren(robot, {"material", "gazebo", "transmission"});
        for (const auto& [jointWhere, link] : jointLinks)
            if (linkNames.count(link) == 0)
                throw InputError(jointWhere, "unknown link '" + link + "'");
        std::vector<std::string> roots;
        for (const std::string& link : linkNames)
            if (parentOfChild.count(link) == 0)
                roots.push_back(link);
        if (roots.size() != 1)
        {
            std::string list;
            for (const std::string& r : roots)
                list += (list.empty() ? "'" : ", '") + r + "'";
            throw InputError(where, roots.empty() ? "no root link (the joints form a cycle)"
                                                  : "the link tree must have one root, found " + list);
        }
        // One root and one parent per link still allow a cycle beside the tree; urdfdom would build it (and
        // leak it: its links hold their children by shared pointers, found by fuzz_robot).
        std::map<std::string, bool> reachesRoot{{roots.front(), true}};
        for (const std::string& link : linkNames)
        {
            std::vector<std::string> path;
            std::string current = link;
            while (reachesRoot.count(current) == 0)
            {
                if (std::find(path.begin(), path.end(), current) != path.end())
                    throw InputError(where + ": joint '" + parentOfChild[current] + "'",
                                     "closes a cycle of links through '" + current + "' (a URDF is a tree)");
                path.push_back(current);
                current = parentLinkOf.at(current);
            }
            for (const std::string& onPath : path)
                reachesRoot[onPath] = true;
        }
        std::ostringstream out;
        pt::write_xml(out, tree);
        result.kinematicXml = out.str();
        return result;
    }

    urdf::ModelInterfaceSharedPtr parseKinematics(const std::string& kinematicXml, const std::string& where)
    {
        urdf::ModelInterfaceSharedPtr model;
        std::string message;
        {
            const UrdfdomMessages messages;
            model = urdf::parseURDF(kinematicXml);
            message = messages.firstError();
        }
        if (!model || !model->getRoot())
            throw InputError(where, "urdfdom rejected the robot description" +
                                        (message.empty() ? std::string() : ": " + message));
        return model;
    }
}  // namespace ompl_mgs
