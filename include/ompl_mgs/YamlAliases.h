#pragma once
// YAML aliases (*name) repeat a node without repeating its text: a few hundred bytes of nested aliases stand
// for billions of nodes ("billion laughs"), which a reader that walks the tree, and our writer, would expand.
// Our YAML files need no aliases at all; a configuration may use a few. This counts what they expand to, from
// yaml-cpp's parse events, before the tree is built.

#include <ompl_mgs/InputError.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace ompl_mgs
{
    /// Nodes that aliases may add to a document: more than any file of ours could mean.
    constexpr std::size_t MAX_YAML_ALIAS_NODES = 100000;

    namespace detail
    {
        class AliasExpansion : public YAML::EventHandler
        {
          public:
            struct TooLarge
            {
            };

            void OnDocumentStart(const YAML::Mark&) override {}
            void OnDocumentEnd() override {}
            void OnNull(const YAML::Mark&, YAML::anchor_t anchor) override { leaf(anchor); }
            void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                          const std::string&) override
            {
                leaf(anchor);
            }
            void OnAlias(const YAML::Mark&, YAML::anchor_t anchor) override
            {
                const auto size = sizes_.find(anchor);
                const std::size_t nodes = size == sizes_.end() ? 1 : size->second;
                total_ += nodes;
                aliased_ += nodes;
                if (aliased_ > MAX_YAML_ALIAS_NODES)
                    throw TooLarge();
            }
            void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                                 YAML::EmitterStyle::value) override
            {
                open(anchor);
            }
            void OnSequenceEnd() override { close(); }
            void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t anchor,
                            YAML::EmitterStyle::value) override
            {
                open(anchor);
            }
            void OnMapEnd() override { close(); }

          private:
            void leaf(YAML::anchor_t anchor)
            {
                ++total_;
                if (anchor != YAML::NullAnchor)
                    sizes_[anchor] = 1;
            }
            void open(YAML::anchor_t anchor)
            {
                open_.emplace_back(anchor, total_);
                ++total_;
            }
            void close()
            {
                if (open_.empty())
                    return;
                const auto [anchor, start] = open_.back();
                open_.pop_back();
                if (anchor != YAML::NullAnchor)
                    sizes_[anchor] = total_ - start;
            }

            std::map<YAML::anchor_t, std::size_t> sizes_;  ///< expanded node count of each anchored node
            std::vector<std::pair<YAML::anchor_t, std::size_t>> open_;
            std::size_t total_{0};
            std::size_t aliased_{0};
        };
    }  // namespace detail

    /// @throws InputError(where, ...) when the aliases of text's first document expand to more than
    /// MAX_YAML_ALIAS_NODES nodes. Malformed text passes: the reader that loads it reports that, with its
    /// line.
    inline void checkYamlAliases(const std::string& text, const std::string& where)
    {
        std::istringstream in(text);
        detail::AliasExpansion expansion;
        try
        {
            // The first document only, as YAML::Load reads it. Not until the parser says there is no more:
            // after a lone ',' yaml-cpp 0.7 reports empty documents for ever (found by fuzz_request).
            YAML::Parser parser(in);
            parser.HandleNextDocument(expansion);
        }
        catch (const detail::AliasExpansion::TooLarge&)
        {
            throw InputError(where, "YAML aliases (*name) expand to more than " +
                                        std::to_string(MAX_YAML_ALIAS_NODES) + " nodes");
        }
        catch (const YAML::Exception&)
        {
        }
    }
}  // namespace ompl_mgs
