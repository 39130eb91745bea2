// Ticks a BehaviorTree.CPP XML tree the way `jamb bench tree` ticks its YAML twin: the main
// tree with BehaviorTree.CPP's built-in leaves, `tickOnce()` from Idle over and over (a
// finished tree starts again at the next tick), no loggers. Prints the median ticks per
// second of `--runs` runs of `--seconds` each, and the root status of the first tick.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "behaviortree_cpp/bt_factory.h"

int main(int argc, char** argv)
{
  if(argc < 2)
  {
    std::fprintf(stderr, "usage: %s TREE.xml [--seconds S] [--runs N]\n", argv[0]);
    return 2;
  }
  double seconds = 0.5;
  int runs = 5;
  for(int i = 2; i + 1 < argc; i += 2)
  {
    if(std::strcmp(argv[i], "--seconds") == 0)
      seconds = std::atof(argv[i + 1]);
    else if(std::strcmp(argv[i], "--runs") == 0)
      runs = std::atoi(argv[i + 1]);
  }
  BT::BehaviorTreeFactory factory;
  BT::Tree tree;
  try
  {
    tree = factory.createTreeFromFile(argv[1]);
  }
  catch(const std::exception& e)
  {
    std::fprintf(stderr, "%s: %s\n", argv[1], e.what());
    return 1;
  }
  const auto first = tree.tickOnce();
  for(int i = 0; i < 100; i++)
    tree.tickOnce();
  using clock = std::chrono::steady_clock;
  std::vector<double> rates;
  for(int r = 0; r < runs; r++)
  {
    const auto start = clock::now();
    const auto budget = std::chrono::duration<double>(seconds);
    long ticks = 0;
    long batch = 16;
    while(clock::now() - start < budget)
    {
      for(long i = 0; i < batch; i++)
        tree.tickOnce();
      ticks += batch;
      batch = std::min(batch * 2, 4096L);
    }
    const double elapsed = std::chrono::duration<double>(clock::now() - start).count();
    rates.push_back(ticks / elapsed);
  }
  std::sort(rates.begin(), rates.end());
  std::printf("root status: %s\n", BT::toStr(first).c_str());
  std::printf("ticks_per_second: %.0f\n", rates[rates.size() / 2]);
  return 0;
}
