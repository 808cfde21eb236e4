#include <ompl_mgs/view/JsonWriter.h>
#include <ompl_mgs/view/PlanViewData.h>

namespace ompl_mgs
{
    namespace
    {
        /// Empty arrays are null: the layer is not known (not "known to be empty").
        template <typename T>
        void base64OrNull(JsonWriter& json, const std::vector<T>& values)
        {
            if (values.empty())
                json.null();
            else
                json.base64(values);
        }

        std::vector<double> values(const Eigen::Vector3d& v)
        {
            return {v.x(), v.y(), v.z()};
        }

        void writePlaced(JsonWriter& json, const PlacedShape& placed)
        {
            json.beginObject();
            json.key("shape").value(placed.shape);
            const auto pose = poseValues(placed.pose);
            json.key("pose").numbers({pose.begin(), pose.end()});
            json.key("label").value(placed.label);
            json.endObject();
        }

        void writeStrings(JsonWriter& json, const std::vector<std::string>& texts)
        {
            json.beginArray();
            for (const std::string& t : texts)
                json.value(t);
            json.endArray();
        }

        void writeSearch(JsonWriter& json, const SearchLayers& s)
        {
            json.beginObject();
            json.key("colour_by").value(s.colourBy);
            json.key("count").value(s.stateCount());
            json.key("positions").base64(s.positions);
            json.key("tags").base64(s.tags);
            json.key("order").base64(s.order);
            base64OrNull(json.key("expanded"), s.expanded);
            json.key("expanded_source").value(s.expandedSource);
            base64OrNull(json.key("expanded_by"), s.expandedBy);
            base64OrNull(json.key("expansion"), s.expansion);
            json.key("edges").base64(s.edges);
            json.key("roots").beginArray();
            for (const SubGraphRootView& r : s.roots)
            {
                json.beginObject();
                json.key("id").value(static_cast<int>(r.id));
                json.key("kind").value(r.kind);
                json.key("position").numbers(values(r.position));
                json.key("active").value(r.active);
                json.key("held_by").value(r.heldBy);
                json.endObject();
            }
            json.endArray();
            json.key("voxel_size").value(s.voxelSize);
            json.key("attractors").beginArray();
            for (const AttractorView& a : s.attractors)
            {
                json.beginObject();
                json.key("position").numbers(values(a.position));
                json.key("forward").value(a.forward);
                json.key("valid").value(a.valid);
                json.key("root").value(a.root);
                json.endObject();
            }
            json.endArray();
            json.key("field");
            if (!s.field)
                json.null();
            else
            {
                const FieldView& f = *s.field;
                json.beginObject();
                json.key("lower").numbers(values(f.lower));
                json.key("resolution").value(f.resolution);
                json.key("size").numbers({double(f.size.x()), double(f.size.y()), double(f.size.z())});
                json.key("goal").numbers(values(f.goal));
                json.key("cells").base64(f.cells);
                json.endObject();
            }
            json.key("merges");
            if (s.merges < 0)
                json.null();
            else
                json.value(s.merges);
            json.key("notes");
            writeStrings(json, s.notes);
            json.endObject();
        }
    }  // namespace

    std::array<double, 7> poseValues(const Eigen::Isometry3d& pose)
    {
        const Eigen::Quaterniond q(pose.rotation());
        return {pose.translation().x(),
                pose.translation().y(),
                pose.translation().z(),
                q.x(),
                q.y(),
                q.z(),
                q.w()};
    }

    std::string PlanViewData::toJson() const
    {
        JsonWriter json;
        json.beginObject();
        json.key("format").value("ompl_mgs.plan_view");
        json.key("version").value(FORMAT_VERSION);
        json.key("query").beginObject();
        json.key("robot").value(robot);
        json.key("group").value(group);
        json.key("planner").value(planner);
        json.key("status").value(status);
        json.key("solved").value(solved);
        json.key("scene").value(scene);
        json.key("request").value(request);
        json.key("end_effector").value(endEffector);
        json.endObject();
        json.key("counters").beginObject();
        for (const auto& [name, value] : counters)
            json.key(name).value(value);
        json.endObject();
        json.key("notes");
        writeStrings(json, notes);

        json.key("shapes").beginArray();
        for (const ViewShape& s : shapes)
        {
            json.beginObject();
            json.key("kind").value(s.kind);
            json.key("size").numbers(s.size);
            if (s.kind == "mesh")
            {
                json.key("vertices").base64(s.vertices);
                json.key("triangles").base64(s.triangles);
            }
            json.endObject();
        }
        json.endArray();
        json.key("obstacles").beginArray();
        for (const PlacedShape& o : obstacles)
            writePlaced(json, o);
        json.endArray();
        json.key("links").beginArray();
        for (const ViewLink& l : links)
        {
            json.beginObject();
            json.key("name").value(l.name);
            json.key("parent").value(l.parent);
            json.key("shapes").beginArray();
            for (const PlacedShape& s : l.shapes)
                writePlaced(json, s);
            json.endArray();
            json.endObject();
        }
        json.endArray();

        json.key("poses").beginObject();
        json.key("start").base64(startPoses);
        base64OrNull(json.key("goal"), goalPoses);
        json.key("frames").value(frameCount());
        json.key("path").base64(pathPoses);
        json.key("waypoints").base64(waypointFrames);
        json.key("invalid").base64(invalidFrames);
        json.key("end_effector").base64(endEffectorPath);
        json.endObject();
        json.key("goal_target");
        if (goalTarget)
            json.numbers(values(*goalTarget));
        else
            json.null();
        json.key("search");
        writeSearch(json, search);
        json.endObject();
        return json.text();
    }
}  // namespace ompl_mgs
