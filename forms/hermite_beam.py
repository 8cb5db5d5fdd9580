# Euler-Bernoulli beam on Basix's cubic Hermite element, kept only for the
# test that shows why it is not used: DOLFINx 0.5.2 never maps Hermite's
# derivative degrees of freedom from reference to physical coordinates, so
# the beam is right on a uniform mesh of equal cells and wrong on any other
# (tests/unit/test_forms.cpp).
import basix
import basix.ufl_wrapper
import ufl

element = basix.ufl_wrapper.create_element(basix.ElementFamily.Hermite,
                                           "interval", 3)
mesh = ufl.Mesh(ufl.VectorElement("Lagrange", ufl.interval, 1))
V = ufl.FunctionSpace(mesh, element)
u = ufl.TrialFunction(V)
v = ufl.TestFunction(V)
EI = ufl.Constant(mesh)   # bending stiffness [N m^2]
rho_a = ufl.Constant(mesh)  # mass per length [kg/m]

a = EI * u.dx(0).dx(0) * v.dx(0).dx(0) * ufl.dx
m = rho_a * u * v * ufl.dx

forms = [a, m]
