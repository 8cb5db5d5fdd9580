# Kirchhoff plate forms for the FE photoplate (UFL; compiled by FFCx at build time).
#
# Mass form of the plate equation (paper Eq. 6/9): M = int rho_s h w v dx  [kg]
# on Lagrange P2 triangles. The stiffness (C0 interior penalty), damping and
# photo-moment load forms join this file with the FE plate.
import ufl

cell = ufl.triangle
element = ufl.FiniteElement("Lagrange", cell, 2)
coord = ufl.VectorElement("Lagrange", cell, 1)
mesh = ufl.Mesh(coord)
V = ufl.FunctionSpace(mesh, element)

w = ufl.TrialFunction(V)
v = ufl.TestFunction(V)
# Areal density rho_s * h [kg/m^2]
rho_h = ufl.Constant(mesh)

M = rho_h * w * v * ufl.dx

forms = [M]
