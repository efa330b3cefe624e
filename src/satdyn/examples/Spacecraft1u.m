% Spacecraft1u.m -- Spacecraft2 with uncertain parameters (ureal).
% SDT data file (see the Satellite Dynamics Toolbox user guide, section 3.9).
% "Based on example 2": the data of Spacecraft2.m (section 3.5: the solar
% array on a revolute joint about z_a, tilted by 10 degrees) with nine
% uncertain parameters on the masses, centres of mass and anchoring points of
% the platform and of the appendages. Data fitted by scripts/fit_spacecraft1.py,
% not the data of the original toolbox.

% Uncertain parameters (Robust Control Toolbox):
MB_m = ureal('MB_m',100,'Percentage',10);          % platform mass (kg)
SA1_CGx = ureal('SA1_CGx',1,'Percentage',10);      % solar array centre of mass (m)
SA1_Px = ureal('SA1_Px',0,'Range',[-0.01 0.01]);   % solar array anchoring point (m)
SA1_Py = ureal('SA1_Py',1,'Percentage',10);
SA1_m = ureal('SA1_m',50,'Percentage',10);         % solar array mass (kg)
SA2_CGy = ureal('SA2_CGy',1,'Percentage',10);      % antenna centre of mass (m)
SA2_Py = ureal('SA2_Py',-1,'Percentage',10);       % antenna anchoring point (m)
SA2_Pz = ureal('SA2_Pz',0,'Range',[-0.01 0.01]);
SA2_m = ureal('SA2_m',20,'Percentage',10);         % antenna mass (kg)

MB.Name = 'Platform';
MB.cg = [0.3245; 0.0645; 0];      % [OB] in (O,X,Y,Z) (m)
MB.m = MB_m;                      % mass (kg)
MB.Ixx = 38.25; MB.Iyy = 54.34; MB.Izz = 71.76; % inertia at B (kg m^2)
MB.Ixy = -20.3; MB.Ixz = -8.16; MB.Iyz = 7.778;

nappend = 2;

% Solar array: spans x_a over 2 m, x_a along +Y of the platform.
SA{1}.Name = 'Solar Array';
SA{1}.P = [SA1_Px; SA1_Py; 0];    % anchoring point in (O,X,Y,Z) (m)
SA{1}.TM = [0 -1 0; 1 0 0; 0 0 1];% columns: x_a, y_a, z_a in (X,Y,Z)
SA{1}.pivot = 1;                  % revolute joint at P
SA{1}.pivotdir = [0; 0; 1];       % about z_a
SA{1}.angle = 10;                 % tilt (deg)
SA{1}.cg = [SA1_CGx; 0; 0];       % [PA] in R_a (m)
SA{1}.m = SA1_m;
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
SA{2}.P(2) = SA2_Py;
SA{2}.P(3) = SA2_Pz;
SA{2}.TM = [-1 0 0; 0 -1 0; 0 0 1];
SA{2}.pivot = 0;
SA{2}.cg = [0; SA2_CGy; 0];
SA{2}.m = SA2_m;
SA{2}.Ixx = 8.896; SA{2}.Iyy = 11.72; SA{2}.Izz = 15.8;
SA{2}.Ixy = 0; SA{2}.Ixz = 0; SA{2}.Iyz = 0;
SA{2}.flex = 2;
SA{2}.L = [-0.349  0.013 -0.287  2.078  0.392 -1.619; % bending in z_a
            2.064  0.225 -1.198 -1.984 -1.406 -4.394; % bending in x_a
                0      0      0      0  0.806      0]; % torsion about y_a
SA{2}.wi = [8 15 20];
SA{2}.z = [0.005 0.005 0.005];
