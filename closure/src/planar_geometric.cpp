#include <poinsot/closure/planar_geometric.h>
