% Spacecraft1_debris.m -- Spacecraft1.m as the debris held by the arm in the
% exercise of the Satellite Dynamics Toolbox user guide, section 3.10 (see
% Exercise_SpaceRoboticArm.m and Segment6.m): the data of Spacecraft1.m, completed
% as the guide's solution does to take the interface point P7 as the reference
% point instead of O7 ([O7P7] = [-0.3 0 -1.2] in R_a7).
% Data fitted by scripts/fit_spacecraft1.py, not the original toolbox's.

MB.Name = 'Platform';
MB.cg = [0.3245; 0.0645; 0];      % [OB] in (O,X,Y,Z) (m)
MB.m = 100;                       % mass (kg)
MB.Ixx = 38.25; MB.Iyy = 54.34; MB.Izz = 71.76; % inertia at B (kg m^2)
MB.Ixy = -20.3; MB.Ixz = -8.16; MB.Iyz = 7.778;

nappend = 2;

% Solar array: spans x_a over 2 m, x_a along +Y of the platform.
SA{1}.Name = 'Solar Array';
SA{1}.P = [0; 1; 0];              % anchoring point in (O,X,Y,Z) (m)
SA{1}.TM = [0 -1 0; 1 0 0; 0 0 1];% columns: x_a, y_a, z_a in (X,Y,Z)
SA{1}.pivot = 0;
SA{1}.cg = [1; 0; 0];             % [PA] in R_a (m)
SA{1}.m = 50;
SA{1}.Ixx = 11.95; SA{1}.Iyy = 22.55; SA{1}.Izz = 22.38;
SA{1}.Ixy = 0; SA{1}.Ixz = 0; SA{1}.Iyz = 0;
SA{1}.flex = 2;                   % participation factors given at P
SA{1}.L = [-1.063 -1.244  2.996  0.247 -4.698 -0.332; % out-of-plane bending
             0.74  3.093  1.357  0.781 -3.384  5.234; % in-plane bending
                0      0      0  2.291      0      0]; % torsion about x_a
SA{1}.wi = [8 15 20];             % rad/s
SA{1}.z = [0.005 0.005 0.005];

% Antenna: spans y_a over 2 m, y_a along -Y of the platform.
SA{2}.Name = 'Antenna';
SA{2}.P = [0; -1; 0];
SA{2}.TM = [-1 0 0; 0 -1 0; 0 0 1];
SA{2}.pivot = 0;
SA{2}.cg = [0; 1; 0];
SA{2}.m = 20;
SA{2}.Ixx = 8.896; SA{2}.Iyy = 11.72; SA{2}.Izz = 15.8;
SA{2}.Ixy = 0; SA{2}.Ixz = 0; SA{2}.Iyz = 0;
SA{2}.flex = 2;
SA{2}.L = [-0.349  0.013 -0.287  2.078  0.392 -1.619; % bending in z_a
            2.064  0.225 -1.198 -1.984 -1.406 -4.394; % bending in x_a
                0      0      0      0  0.806      0]; % torsion about y_a
SA{2}.wi = [8 15 20];
SA{2}.z = [0.005 0.005 0.005];

% DEBRIS case: taking into account P7_O7:
MB.cg = MB.cg + [0.3;0;1.2];
SA{1}.P = SA{1}.P + [0.3;0;1.2];
SA{2}.P = SA{2}.P + [0.3;0;1.2];
