% Exercise_SpaceRoboticArm.m -- the exercise of the Satellite Dynamics Toolbox
% user guide, section 3.10: the chaser and arm of SpaceRoboticArm.m holding the
% spacecraft of Spacecraft1.m as a debris at the end effector's point P7.
% The same vehicle as SpaceRoboticArm.m; it sets the global debris, which makes
% Segment6.m carry Spacecraft1_debris.m (the guide's completion of Segment6.m).
% Data fitted by scripts/fit_space_robotic_arm.py (see SpaceRoboticArm.m), not
% the original toolbox's.
%
% The global variable config (1x6, deg) sets the angles of the six joints; the
% configuration [0 30 120 0 0 0] when the caller sets none:
%   >> global config; config = [0 0 90 0 45 0]; mod = main('Exercise_SpaceRoboticArm');
%   satdyn.sdt.main('Exercise_SpaceRoboticArm', config=[0, 0, 90, 0, 45, 0])
global config
if isempty(config), config = [0 30 120 0 0 0]; end
global debris      % Segment6.m holds the debris Spacecraft1_debris.m when set
debris = 1;
disp(['Angular configuration: ' num2str(config, '%g  ')])

MB.Name = 'Main_body';
MB.cg = [1.341477869e-06; -0.000170826491; 0.0696154836];   % [OB] in (O,X,Y,Z) (m)
MB.m = 1058.61381;
MB.Ixx = 764.2649565; MB.Iyy = 750.8156881; MB.Izz = 667.2161067;
MB.Ixy = 0.01752396805; MB.Ixz = -0.00124888426; MB.Iyz = 0.9051697311;

nappend = 1;
% The arm: Segment1.m describes link 1 and, through its sub-files, the rest.
SA{1}.Name = 'Link#1';
SA{1}.P = [-6.03402e-06; 0.000365652; 1.27455];   % shoulder, above the main body's centre of mass
SA{1}.TM = eye(3);
SA{1}.pivot = 1;                  % shoulder yaw, about z_a (+Z)
SA{1}.pivotdir = [0; 0; 1];
SA{1}.angle = config(1);
SA{1}.filename = 'Segment1';
