# The paper's 24 figures, for the report's status table: the paper's own title (shortened), the
# paper section it belongs to, and the panels that are photographs (they cannot be rebuilt;
# the rest of such a figure can). Whether a figure is reproduced, reproduced with differences
# or pending is not typed here: the report reads it from the configured figures and captions.
1:  {section: "2.1", title: "Modeling of the flapping robot: da Vinci's design, insect flight muscles, the mechanical model", photographs: [a, b]}
2:  {section: "3.1", title: "Nonlinear potential energy PEN"}
3:  {section: "3.1", title: "Potential energy at the equilibria, PEN1 and PEN2"}
4:  {section: "3.2", title: "Nonlinear static moment of force M_s"}
5:  {section: "3.3", title: "Hamiltonian surfaces and phase portraits"}
6:  {section: "4.1", title: "Equilibrium surfaces and bifurcation diagrams"}
7:  {section: "4.2", title: "Nonlinear stiffness K"}
8:  {section: "4.2", title: "Zero-stiffness set B0"}
9:  {section: "4.2", title: "Stiffness at the equilibria"}
10: {section: "4.3", title: "Bifurcation sets B1 and B2"}
11: {section: "4.4", title: "Classification of the singular points"}
12: {section: "5.1", title: "Free vibration response: heteroclinic, dn and cn orbits"}
13: {section: "5.1", title: "Natural frequencies at the equilibria"}
14: {section: "5.1", title: "Amplitude-frequency (backbone) curves of the free vibration"}
15: {section: "5.2", title: "Amplitude-frequency surfaces of the Duffing approximation"}
16: {section: "5.3.1", title: "Hamiltonian H3 of the double-well Duffing approximation"}
17: {section: "5.3.1", title: "Chaotic thresholds of the double-well Duffing approximation"}
18: {section: "5.3.2", title: "Hamiltonian H4 of the pendulum approximation"}
19: {section: "5.3.2", title: "Chaotic thresholds of the pendulum approximation"}
20: {section: "5.3.3", title: "Hamiltonian H5 of the soft single-well Duffing approximation"}
21: {section: "5.3.3", title: "Chaotic thresholds of the soft single-well Duffing approximation"}
22: {section: "6.1", title: "Static moment test: prototype and moment-angle curve", photographs: [a]}
23: {section: "6.2", title: "Free periodic response: setup and amplitude-frequency data", photographs: [a]}
24: {section: "6.3", title: "Forced response: setup and amplitude-frequency sweeps", photographs: [a]}
