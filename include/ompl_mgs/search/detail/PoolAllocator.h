#pragma once
// A fixed-block pool for node-based containers (the std::set trees of OPEN and FOCAL), so inserting a node
// into a queue reuses freed blocks instead of calling the heap for every entry.

#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace ompl_mgs
{
    class BlockPool
    {
      public:
        void* allocate(std::size_t bytes)
        {
            if (blockSize_ == 0)
                blockSize_ = roundUp(bytes);
            if (roundUp(bytes) != blockSize_)
                return ::operator new(bytes);
            if (free_ != nullptr)
            {
                FreeBlock* b = free_;
                free_ = b->next;
                return b;
            }
            if (used_ == BLOCKS_PER_CHUNK || chunks_.empty())
            {
                chunks_.emplace_back(new unsigned char[blockSize_ * BLOCKS_PER_CHUNK]);
                used_ = 0;
            }
            return chunks_.back().get() + blockSize_ * used_++;
        }
        void deallocate(void* p, std::size_t bytes)
        {
            if (roundUp(bytes) != blockSize_)
            {
                ::operator delete(p);
                return;
            }
            auto* b = static_cast<FreeBlock*>(p);
            b->next = free_;
            free_ = b;
        }
        std::size_t bytesReserved() const { return chunks_.size() * blockSize_ * BLOCKS_PER_CHUNK; }

      private:
        struct FreeBlock
        {
            FreeBlock* next;
        };
        static constexpr std::size_t BLOCKS_PER_CHUNK = 4096;
        static std::size_t roundUp(std::size_t bytes)
        {
            const std::size_t a = alignof(std::max_align_t);
            bytes = bytes < sizeof(FreeBlock) ? sizeof(FreeBlock) : bytes;
            return (bytes + a - 1) / a * a;
        }
        std::size_t blockSize_ = 0;
        std::vector<std::unique_ptr<unsigned char[]>> chunks_;
        std::size_t used_ = 0;
        FreeBlock* free_ = nullptr;
    };

    template <class T>
    class PoolAllocator
    {
      public:
        using value_type = T;
        PoolAllocator() : pool_(std::make_shared<BlockPool>()) {}
        template <class U>
        PoolAllocator(const PoolAllocator<U>& other) : pool_(other.pool())
        {
        }
        T* allocate(std::size_t n)
        {
            if (n == 1)
                return static_cast<T*>(pool_->allocate(sizeof(T)));
            return static_cast<T*>(::operator new(n * sizeof(T)));
        }
        void deallocate(T* p, std::size_t n)
        {
            if (n == 1)
                pool_->deallocate(p, sizeof(T));
            else
                ::operator delete(p);
        }
        const std::shared_ptr<BlockPool>& pool() const { return pool_; }
        template <class U>
        bool operator==(const PoolAllocator<U>& o) const
        {
            return pool_ == o.pool();
        }
        template <class U>
        bool operator!=(const PoolAllocator<U>& o) const
        {
            return pool_ != o.pool();
        }

      private:
        std::shared_ptr<BlockPool> pool_;
    };
}  // namespace ompl_mgs
