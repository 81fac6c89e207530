# twin/: the MuJoCo world, agents, scenario runner and CLI (filled in by the twin work).
