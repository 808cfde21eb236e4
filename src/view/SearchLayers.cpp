#include <ompl_mgs/mgs/MgsSearch.h>
#include <ompl_mgs/planners/BestFirstPlanner.h>
#include <ompl_mgs/planners/MGS.h>
#include <ompl_mgs/roots/WorkspaceRootSelector.h>
#include <ompl_mgs/search/BestFirstSearch.h>
#include <ompl_mgs/search/LatticeGraph.h>
#include <ompl_mgs/view/SearchLayers.h>

#include <algorithm>
#include <unordered_map>

#include "ViewKinematics.h"

namespace ob = ompl::base;

namespace ompl_mgs
{
    namespace
    {
        /// Node id of each node state of a table: PlannerData hands out the planner's own state pointers.
        std::unordered_map<const ob::State*, NodeId> nodeIds(const NodeTable& nodes)
        {
            std::unordered_map<const ob::State*, NodeId> ids;
            ids.reserve(nodes.size());
            for (NodeId id = 0; id < nodes.size(); ++id)
                ids.emplace(nodes.state(id), id);
            return ids;
        }

        /// The sub-graph roots of an MGS search, with what became of each.
        void readRoots(const MgsSearch& search, const ob::PlannerData& data, ViewKinematics& kinematics,
                       int link, SearchLayers& layers)
        {
            const std::vector<NodeId>& goals = search.goalNodes();
            for (std::size_t i = 0; i < search.subgraphCount(); ++i)
            {
                const SubGraph& graph = search.subgraph(i);
                const ob::State* state = search.nodes().state(graph.root());
                SubGraphRootView root{static_cast<unsigned int>(graph.id()), "root",
                                      kinematics.linkPosition(state, link), graph.active()};
                if (graph.isAnchor())
                    root.kind = "start";
                else if (std::find(goals.begin(), goals.end(), graph.root()) != goals.end())
                    root.kind = "goal";
                if (!graph.active())
                {
                    const unsigned int vertex = data.vertexIndex(ob::PlannerDataVertex(state));
                    if (vertex != ob::PlannerData::INVALID_INDEX)
                        root.heldBy = data.getVertex(vertex).getTag();
                }
                layers.roots.push_back(root);
            }
        }

        /// Attractors and the BFS field of workspace root selection, when MGS used it.
        void readWorkspaceRoots(const MGS& mgs, SearchLayers& layers)
        {
            const auto selector = std::dynamic_pointer_cast<WorkspaceRootSelector>(mgs.getRootSelector());
            if (!selector || mgs.getRootSelection() != selector->name())
            {
                layers.notes.push_back("no attractors or heuristic field: MGS's root selection is '" +
                                       mgs.getRootSelection() + "', not workspace attractors");
                return;
            }
            const WorkspaceAttractors* bfs = selector->attractorField();
            if (bfs == nullptr)
            {
                layers.notes.push_back("no attractors or heuristic field: root selection did not run");
                return;
            }
            for (const AttractorRecord& a : selector->attractors())
                layers.attractors.push_back({a.position, a.forward, a.valid, a.root});
            const OccupancyGrid3D& grid = selector->grid();
            layers.voxelSize = grid.resolution();
            const auto distance = selector->distanceField();
            if (!distance)
                return;
            FieldView field;
            field.lower = grid.lower();
            field.resolution = grid.resolution();
            field.size = grid.size();
            field.goal = selector->goalPosition();
            field.cells.resize(grid.cellCount());
            for (std::size_t c = 0; c < grid.cellCount(); ++c)
            {
                const std::int32_t steps = std::clamp<std::int32_t>(distance->steps(c), 0, 0x7fff);
                field.cells[c] = static_cast<std::uint16_t>(steps | (grid.occupied(c) ? 0x8000 : 0));
            }
            layers.field = std::move(field);
        }
    }  // namespace

    void prepareForView(ob::Planner& planner)
    {
        if (auto* mgs = dynamic_cast<MGS*>(&planner))
            mgs->setLogExpansions(true);
        else if (auto* bestFirst = dynamic_cast<BestFirstPlanner*>(&planner))
            bestFirst->setLogExpansions(true);
    }

    SearchLayers readSearchLayers(const ProblemContext& context, const ob::Planner& planner,
                                  const ob::PlannerData& data, int endEffectorLink)
    {
        SearchLayers layers;
        ViewKinematics kinematics(context);
        const unsigned int n = data.numVertices();
        layers.positions.reserve(3 * std::size_t(n));
        layers.tags.reserve(n);
        bool oneTag = true;
        for (unsigned int i = 0; i < n; ++i)
        {
            const ob::PlannerDataVertex& vertex = data.getVertex(i);
            const Eigen::Vector3d p = kinematics.linkPosition(vertex.getState(), endEffectorLink);
            for (int k = 0; k < 3; ++k)
                layers.positions.push_back(static_cast<float>(p[k]));
            layers.tags.push_back(static_cast<std::uint16_t>(std::clamp(vertex.getTag(), 0, 0xffff)));
            oneTag = oneTag && vertex.getTag() == data.getVertex(0).getTag();
        }
        std::vector<std::uint8_t> hasChild(n, 0);
        std::vector<unsigned int> out;
        for (unsigned int i = 0; i < n; ++i)
        {
            data.getEdges(i, out);
            std::sort(out.begin(), out.end());  // the graph's own order is not part of the data
            for (unsigned int j : out)
            {
                layers.edges.push_back(i);
                layers.edges.push_back(j);
            }
            hasChild[i] = out.empty() ? 0 : 1;
        }

        const auto* mgs = dynamic_cast<const MGS*>(&planner);
        const auto* lattice = dynamic_cast<const LatticePlannerBase*>(&planner);
        // Every lattice planner's nodes are its query graph's (MGS's sub-graphs included).
        const NodeTable* nodes = nullptr;
        if (lattice != nullptr && lattice->graph() != nullptr)
            nodes = &lattice->graph()->nodes();

        layers.order.resize(n);
        std::vector<unsigned int> vertexOfNode;  // NodeId -> vertex index, n when not in PlannerData
        if (nodes != nullptr)
        {
            const auto ids = nodeIds(*nodes);
            vertexOfNode.assign(nodes->size(), n);
            for (unsigned int i = 0; i < n; ++i)
            {
                const auto it = ids.find(data.getVertex(i).getState());
                layers.order[i] = it == ids.end() ? i : it->second;
                if (it != ids.end())
                    vertexOfNode[it->second] = i;
            }
        }
        else
            for (unsigned int i = 0; i < n; ++i)
                layers.order[i] = i;

        if (mgs != nullptr)
        {
            layers.colourBy = "subgraph";
            const auto merges = data.properties.find("merges INTEGER");
            layers.merges = merges == data.properties.end() ? 0 : std::stoll(merges->second);
            if (const MgsSearch* search = mgs->search())
            {
                layers.expanded.resize(n);
                for (unsigned int i = 0; i < n; ++i)
                    layers.expanded[i] = search->expansionCount(layers.order[i]) > 0 ? 1 : 0;
                layers.expandedSource = "MGS's expansion counts";
                readRoots(*search, data, kinematics, endEffectorLink, layers);
                if (!search->expansionLog().empty())
                {
                    layers.expandedBy.assign(n, SearchLayers::NOT_EXPANDED_BY);
                    layers.expansion.assign(n, SearchLayers::NOT_EXPANDED);
                    const auto& log = search->expansionLog();
                    for (std::size_t k = 0; k < log.size(); ++k)
                    {
                        const auto [node, graph] = log[k];
                        const unsigned int v = node < vertexOfNode.size() ? vertexOfNode[node] : n;
                        if (v < n && layers.expansion[v] == SearchLayers::NOT_EXPANDED)
                        {
                            layers.expandedBy[v] = static_cast<std::uint16_t>(graph);
                            layers.expansion[v] = static_cast<std::uint32_t>(k);
                        }
                    }
                }
            }
            readWorkspaceRoots(*mgs, layers);
            if (layers.merges > 0)
                layers.notes.push_back(
                    "merge positions are not recorded by MGS: a merged sub-graph's root is drawn hollow, "
                    "tagged with the sub-graph that holds it now");
        }
        else
        {
            layers.colourBy = oneTag ? "order" : "tag";
            const auto* bestFirst = dynamic_cast<const BestFirstPlanner*>(&planner);
            if (bestFirst != nullptr && bestFirst->search() != nullptr &&
                !bestFirst->search()->expansionLog().empty())
            {
                // The search's own expansion log (prepareForView switched it on): the true expansion order.
                const auto& log = bestFirst->search()->expansionLog();
                layers.expanded.assign(n, 0);
                layers.expansion.assign(n, SearchLayers::NOT_EXPANDED);
                for (std::size_t k = 0; k < log.size(); ++k)
                {
                    const unsigned int v = log[k] < vertexOfNode.size() ? vertexOfNode[log[k]] : n;
                    if (v < n && layers.expansion[v] == SearchLayers::NOT_EXPANDED)
                    {
                        layers.expanded[v] = 1;
                        layers.expansion[v] = static_cast<std::uint32_t>(k);
                    }
                }
                layers.expandedSource = "the search's expansion log";
            }
            else if (lattice != nullptr)
            {
                layers.expanded = hasChild;
                layers.expandedSource =
                    "states that are another's parent (the planner keeps no expansion list)";
            }
        }
        if (n == 0)
            layers.notes.push_back("the planner's graph is empty: no search to show");
        return layers;
    }
}  // namespace ompl_mgs
