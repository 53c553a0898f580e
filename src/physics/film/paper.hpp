#pragma once
// The paper's film law (paper.cpp) and its one row, which the surface law's sphere shares.
#include "physics/film/film_law.hpp"

namespace bubbledem {

std::shared_ptr<const FilmLaw> make_paper_film();

// The film row at the closest point: lubrication (Taylor's, at lubrication_radius_m), van der
// Waals, double layer and hydrophobic forces with R*, the contact spring-dashpot.
void add_sphere_film_row(const FilmContext& c, ForceAssembly& a, double lubrication_radius_m);

}  // namespace bubbledem
