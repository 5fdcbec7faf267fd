# Built-in HOSPITAL environment of mllm-search, in the vector floor-plan format of
# docs/environments.md.
#
# It follows the layout of the AWS RoboMaker Hospital World
# (repository aws-robotics/aws-robomaker-hospital-world, branch ros1, worlds/hospital.world,
# MIT No Attribution licence, Copyright 2019 Amazon.com, Inc. or its affiliates): one floor of
# 25.1 m x 56.1 m (the paper says 25 m x 55 m). The walls, door openings, regions and objects below
# were traced by us for mllm-search: walls and doors from a 0.05 m slice of the world's wall mesh
# (hospital.pgm in our data extract), objects from the model poses in hospital.world; footprint
# sizes are our estimates (the furniture meshes are Gazebo Fuel models that are not in the
# repository). The frame is the Gazebo world frame, which is also the map frame (x east, y north,
# metres), so a pose here is a pose in the simulated world.
#
# Layout: a main lobby with a round nurses' station in the middle of the north half, the elevator
# lobby and two stair halls north of it, exam rooms and storage rooms on both sides; two corridors
# run south from the lobby past the patient rooms and wards (west and east wings) and a central
# block of doctors' offices, restrooms, the operating room and the X-ray room; the staff lounge
# and the recovery ward are at the south end, a corridor runs along the south wall.
#
# Simplifications: wall centre lines are the measured ones rounded to 0.025 m, walls are 0.15 m or
# 0.2 m thick (the slice shows 0.15-0.25 m); doors are the openings seen in the slice (0.9 m single
# and 1.45 m double doors); the two stairwells (stairs, landing and the well without floor, west
# and east of the stair halls) and the two elevator shafts are cut out of the outline, so they are
# unknown space, not floor; the
# semicircular nurses' station counter is five straight counter pieces (its two chairs are part of
# the station's mesh); the floor ramp of the elevator lobby (not in the wall mesh, size unknown) is
# left out; the two showers are moved 0.25 m off the wall they stand at; the bed curtains are
# non-blocking (the robot may look behind them); a patient lying in bed (ElderLadyPatient,
# ElderMalePatient) is a bed here; people (staff, visitors, patients) are not objects; models that
# fell out of the world (z = -7.6e8: a storage rack, a chair and a trolley bed) are left out.
# Objects marked "added" are not in hospital.world (ICU monitors and IV stands).
schema_version: 1
name: hospital
title: "General hospital, one floor (after the AWS RoboMaker hospital world)"
resolution: 0.05
wall_thickness: 0.15

# building footprint (outer faces of the outer walls), without the two stairwells north of
# y = 16.975 (west and east of the stair halls) and the two elevator shafts north of y = 19.5
outline:
  - [-12.6, -35.1]
  - [12.55, -35.1]
  - [12.55, 16.975]
  - [5.975, 16.975]
  - [5.975, 21.05]
  - [2.95, 21.05]
  - [2.95, 19.5]
  - [-2.95, 19.5]
  - [-2.95, 21.05]
  - [-6, 21.05]
  - [-6, 16.975]
  - [-12.6, 16.975]

walls:
  # outer shell (open to the elevator shafts between x -2.95 and 2.95 in the north)
  - points: [[-3.025, 20.975], [-12.525, 20.975], [-12.525, -35], [12.475, -35], [12.475, 20.975], [3, 20.975]]
  # south corridor, north side: staff lounge (door x -8.2..-6.75)
  - points: [[-12.525, -32.05], [-6.5, -32.05]]
    thickness: 0.2
  # south corridor, north side: recovery ward (door x -3.3..-1.85)
  - points: [[-3.55, -32.05], [12.475, -32.05]]
    thickness: 0.2
  # west corridor, west side: staff lounge, patient ward, patient rooms (west)
  - points: [[-6.5, -32.05], [-6.5, 3.975]]
    thickness: 0.2
  # west wing cross walls
  - points: [[-12.525, -24.025], [-6.5, -24.025]]
  - points: [[-12.525, -10.025], [-6.5, -10.025]]
  - points: [[-12.525, 3.975], [-6.5, 3.975]]
  # recovery ward: west and north walls, then east corridor, east side (ICU, patient rooms east)
  - points: [[-3.55, -32.05], [-3.55, -26], [6.45, -26], [6.45, 3.975]]
    thickness: 0.2
  # east wing cross walls
  - points: [[6.45, -24.025], [12.475, -24.025]]
  - points: [[6.45, -10.025], [12.475, -10.025]]
  - points: [[6.45, 3.975], [12.475, 3.975]]
  # central block: operating room (west) and X-ray room (east), doors in the north wall
  - points: [[-3.55, -23.05], [3.5, -23.05], [3.5, -16], [-3.55, -16], [-3.55, -23.05]]
    thickness: 0.2
  - points: [[-0.025, -23.05], [-0.025, -16]]
  # central block: two restrooms, doors in the north wall
  - points: [[-3.55, -13.05], [3.5, -13.05], [3.5, -10.05], [-3.55, -10.05], [-3.55, -13.05]]
    thickness: 0.2
  - points: [[-0.025, -13.05], [-0.025, -10.05]]
  # central block: two doctors' offices (with a niche on each corridor side), doors facing the lobby
  - points: [[-3.55, 0], [-3.55, -1.975], [-2.55, -1.975], [-2.55, -5.05], [-3.55, -5.05], [-3.55, -7.05], [3.5, -7.05], [3.5, -5.05], [2.5, -5.05], [2.5, -1.975], [3.5, -1.975], [3.5, 0], [-3.55, 0]]
    thickness: 0.2
  - points: [[-0.025, -7.05], [-0.025, 0]]
  # en-suite toilets of the four wing rooms
  - points: [[-6.5, 1.975], [-8.025, 1.975], [-8.025, -0.525], [-6.5, -0.525]]
  - points: [[-6.5, -12.025], [-8.025, -12.025], [-8.025, -14.525], [-6.5, -14.525]]
  - points: [[6.45, 1.975], [7.975, 1.975], [7.975, -0.525], [6.45, -0.525]]
  - points: [[6.45, -12.025], [7.975, -12.025], [7.975, -14.525], [6.45, -14.525]]
  # exam rooms west of the lobby
  - points: [[-9, 3.975], [-9, 11.975]]
    thickness: 0.2
  - points: [[-12.525, 7.975], [-9, 7.975]]
  # exam rooms east of the lobby
  - points: [[8.95, 3.975], [8.95, 11.975]]
    thickness: 0.2
  - points: [[8.95, 7.975], [12.475, 7.975]]
  # north side of the lobby: storage rooms
  - points: [[-12.525, 11.975], [-6, 11.975]]
  - points: [[5.975, 11.975], [12.475, 11.975]]
  # elevator lobby side walls and the stairwell walls
  - points: [[-6, 11.975], [-6, 16.975]]
    thickness: 0.2
  - points: [[5.975, 11.975], [5.975, 16.975]]
    thickness: 0.2
  - points: [[-12.525, 16.975], [-6, 16.975]]
  - points: [[5.975, 16.975], [12.475, 16.975]]
  - points: [[-12.525, 18.975], [-6, 18.975]]
  - points: [[5.975, 18.975], [12.475, 18.975]]
  # elevator lobby: walls to the stair halls
  - points: [[-6, 14.95], [-3.025, 14.95]]
    thickness: 0.2
  - points: [[3, 14.95], [5.975, 14.95]]
    thickness: 0.2
  - points: [[-3.025, 14.95], [-3.025, 20.975]]
  - points: [[3, 14.95], [3, 20.975]]
  # elevator fronts (the elevator doors are closed)
  - points: [[-3.025, 19.425], [3, 19.425]]

doors:
  - {name: staff_lounge_south, from: [-8.2, -32.05], to: [-6.75, -32.05]}
  - {name: recovery_ward_south, from: [-3.3, -32.05], to: [-1.85, -32.05]}
  - {name: staff_lounge_east, from: [-6.5, -25.7], to: [-6.5, -24.25]}
  - {name: patient_ward, from: [-6.5, -23.8], to: [-6.5, -22.35]}
  - {name: patient_rooms_west, from: [-6.5, -9.8], to: [-6.5, -8.35]}
  - {name: recovery_ward_north, from: [4.7, -26], to: [6.15, -26]}
  - {name: icu, from: [6.45, -23.8], to: [6.45, -22.35]}
  - {name: patient_rooms_east, from: [6.45, -9.8], to: [6.45, -8.35]}
  - {name: operating_room, from: [-3.25, -16], to: [-2.35, -16]}
  - {name: xray_room, from: [2.35, -16], to: [3.25, -16]}
  - {name: restroom_west, from: [-3.25, -10.05], to: [-2.35, -10.05]}
  - {name: restroom_east, from: [2.35, -10.05], to: [3.25, -10.05]}
  - {name: office_west, from: [-3.25, 0], to: [-2.35, 0]}
  - {name: office_east, from: [2.35, 0], to: [3.25, 0]}
  - {name: toilet_patient_rooms_west, from: [-7.65, -0.525], to: [-6.75, -0.525]}
  - {name: toilet_patient_ward, from: [-7.65, -14.525], to: [-6.75, -14.525]}
  - {name: toilet_patient_rooms_east, from: [6.75, -0.525], to: [7.65, -0.525]}
  - {name: toilet_icu, from: [6.75, -14.525], to: [7.65, -14.525]}
  - {name: exam_room_w, from: [-9, 4.35], to: [-9, 5.25]}
  - {name: exam_room_nw, from: [-9, 10.75], to: [-9, 11.65]}
  - {name: exam_room_e, from: [8.95, 4.35], to: [8.95, 5.25]}
  - {name: exam_room_ne, from: [8.95, 10.75], to: [8.95, 11.65]}
  - {name: storage_west, from: [-7.15, 11.975], to: [-6.25, 11.975]}
  - {name: storage_east, from: [6.25, 11.975], to: [7.15, 11.975]}
  - {name: stair_hall_west, from: [-5.65, 14.95], to: [-4.75, 14.95]}
  - {name: stair_hall_east, from: [4.75, 14.95], to: [5.65, 14.95]}
  - {name: elevator_1, from: [-2.3, 19.425], to: [-0.75, 19.425], open: false}
  - {name: elevator_2, from: [0.7, 19.425], to: [2.25, 19.425], open: false}

# the 11 search regions (room interiors, wall faces); corridors, restrooms, storage rooms and the
# stair halls are floor but not search regions
regions:
  - id: main_lobby
    name: "Main Lobby"
    description: "Central hall with the round nurses' station (reception desk), rows of waiting chairs, two vending machines and a wheelchair"
    polygon: [[-8.9, 4.05], [-6.4, 4.05], [-6.4, 0.1], [6.35, 0.1], [6.35, 4.05], [8.85, 4.05], [8.85, 11.9], [-8.9, 11.9]]
  - id: elevator_lobby
    name: "Elevator Lobby"
    description: "Hall in front of the two elevators, with the doors to both stair halls"
    polygon: [[-5.9, 11.9], [5.9, 11.9], [5.9, 14.85], [2.95, 14.85], [2.95, 19.35], [-2.95, 19.35], [-2.95, 14.85], [-5.9, 14.85]]
  - id: exam_rooms
    name: "Exam Rooms"
    description: "Four small exam rooms beside the lobby, each with an examination bed, a metal cabinet and most with a blood pressure monitor"
    polygons:
      - [[-12.45, 8.05], [-9.1, 8.05], [-9.1, 11.9], [-12.45, 11.9]]
      - [[-12.45, 4.05], [-9.1, 4.05], [-9.1, 7.9], [-12.45, 7.9]]
      - [[9.05, 8.05], [12.4, 8.05], [12.4, 11.9], [9.05, 11.9]]
      - [[9.05, 4.05], [12.4, 4.05], [12.4, 7.9], [9.05, 7.9]]
  - id: patient_rooms_west
    name: "Patient Rooms (West)"
    description: "Three curtained bed bays with beds, an over-bed table, medical carts, a storage shelf and an en-suite toilet"
    polygon: [[-12.45, -9.95], [-6.6, -9.95], [-6.6, 3.9], [-12.45, 3.9]]
  - id: patient_rooms_east
    name: "Patient Rooms (East)"
    description: "Three curtained bed bays (two curtains closed) with a bed, a surgical trolley, a storage shelf and an en-suite toilet"
    polygon: [[6.55, -9.95], [12.4, -9.95], [12.4, 3.9], [6.55, 3.9]]
  - id: patient_ward
    name: "Patient Ward"
    description: "Ward with three curtained beds, an IV stand, a blood pressure monitor, medical carts, a storage shelf and a toilet"
    polygon: [[-12.45, -23.95], [-6.6, -23.95], [-6.6, -10.1], [-12.45, -10.1]]
  - id: icu
    name: "ICU"
    description: "Intensive care unit with three curtained beds, patient monitors and IV stands, a storage shelf and a toilet"
    polygon: [[6.55, -23.95], [12.4, -23.95], [12.4, -10.1], [6.55, -10.1]]
  - id: operating_room
    name: "Operating Room"
    description: "Operating theatre with an anesthesia machine, a patient stretcher, an IV stand and instrument carts, and next door the X-ray room with the X-ray machine and surgical trolleys"
    polygons:
      - [[-3.45, -22.95], [-0.1, -22.95], [-0.1, -16.1], [-3.45, -16.1]]
      - [[0.05, -22.95], [3.4, -22.95], [3.4, -16.1], [0.05, -16.1]]
  - id: doctors_offices
    name: "Doctors' Offices"
    description: "Two offices facing the lobby, each with a desk, an office chair, visitor chairs, drawer cabinets and a trash can"
    polygons:
      - [[-3.45, -6.95], [-0.1, -6.95], [-0.1, -0.1], [-3.45, -0.1], [-3.45, -1.85], [-2.45, -1.85], [-2.45, -5.15], [-3.45, -5.15]]
      - [[0.05, -6.95], [3.4, -6.95], [3.4, -5.15], [2.6, -5.15], [2.6, -1.85], [3.4, -1.85], [3.4, -0.1], [0.05, -0.1]]
  - id: staff_lounge
    name: "Staff Lounge"
    description: "Break room with a sofa, two armchairs, a coffee table on a rug, a TV, a kitchen counter and a refrigerator"
    polygon: [[-12.45, -31.95], [-6.6, -31.95], [-6.6, -24.1], [-12.45, -24.1]]
  - id: recovery_ward
    name: "Recovery Ward"
    description: "Large ward at the south end with four closed bed curtains and a trolley"
    polygon: [[-3.45, -31.95], [12.4, -31.95], [12.4, -24.1], [6.55, -24.1], [6.55, -26.1], [-3.45, -26.1]]

# objects: label = category, x/y = footprint centre, size = [length along the object's x, width];
# poses are the model poses of hospital.world (yaw rounded to 1 degree) unless noted
objects:
  # Main Lobby
  - {label: reception desk, name: nurses_station_counter_1, x: 2.872, y: 3.683, yaw_deg: 108, size: [1.95, 1], height: 1.1, blocks: true}
  - {label: reception desk, name: nurses_station_counter_2, x: 1.775, y: 5.193, yaw_deg: 144, size: [1.95, 1], height: 1.1, blocks: true}
  - {label: reception desk, name: nurses_station_counter_3, x: 0, y: 5.77, yaw_deg: 180, size: [1.95, 1], height: 1.1, blocks: true}
  - {label: reception desk, name: nurses_station_counter_4, x: -1.775, y: 5.193, yaw_deg: 216, size: [1.95, 1], height: 1.1, blocks: true}
  - {label: reception desk, name: nurses_station_counter_5, x: -2.872, y: 3.683, yaw_deg: 252, size: [1.95, 1], height: 1.1, blocks: true}
  - {label: chair, name: nurses_station_chair_west, x: -1.2, y: 4.5, yaw_deg: -30, size: [0.5, 0.5], height: 0.9, blocks: true}
  - {label: chair, name: nurses_station_chair_east, x: 1.2, y: 4.5, yaw_deg: 30, size: [0.5, 0.5], height: 0.9, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_1, x: -7.902, y: 6.493, yaw_deg: 0, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_2, x: -7.895, y: 8.02, yaw_deg: 0, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_3, x: -6.391, y: 6.455, yaw_deg: -179, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_4, x: -6.414, y: 8.007, yaw_deg: -179, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_5, x: -6.324, y: 6.475, yaw_deg: 0, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_6, x: -6.324, y: 8.033, yaw_deg: 0, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_7, x: -4.831, y: 6.475, yaw_deg: -179, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_8, x: -4.857, y: 8.033, yaw_deg: -179, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_9, x: 8.189, y: 6.612, yaw_deg: 180, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_10, x: 8.189, y: 8.168, yaw_deg: 180, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_11, x: 6.803, y: 6.601, yaw_deg: 0, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_12, x: 6.803, y: 8.154, yaw_deg: 0, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_13, x: 6.737, y: 6.591, yaw_deg: 180, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_14, x: 6.75, y: 8.155, yaw_deg: 180, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_15, x: 5.179, y: 6.593, yaw_deg: 0, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: chair, name: lobby_waiting_chairs_16, x: 5.181, y: 8.145, yaw_deg: 0, size: [0.5, 1.5], height: 0.8, blocks: true}
  - {label: vending machine, name: lobby_vending_machine_west, x: -8.457, y: 9.631, yaw_deg: 0, size: [0.8, 0.9], height: 1.8, blocks: true}
  - {label: vending machine, name: lobby_vending_machine_east, x: 8.354, y: 9.649, yaw_deg: 0, size: [0.8, 0.9], height: 1.8, blocks: true}
  - {label: wheelchair, name: lobby_wheelchair, x: -5.461, y: 1.236, yaw_deg: -89, size: [1, 0.65], height: 0.95, blocks: true}
  # Elevator Lobby
  - {label: elevator, name: elevator_1, x: -1.51, y: 19.425, yaw_deg: 0, size: [1.55, 0.15], height: 2.2, blocks: false}
  - {label: elevator, name: elevator_2, x: 1.478, y: 19.423, yaw_deg: 0, size: [1.55, 0.15], height: 2.2, blocks: false}
  # Exam Rooms
  - {label: bed, name: exam_room_nw_bed, x: -11.011, y: 8.95, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: exam_room_w_bed, x: -11.025, y: 7.103, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: exam_room_ne_bed, x: 10.617, y: 9.063, yaw_deg: -178, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: exam_room_e_bed, x: 10.601, y: 6.91, yaw_deg: -178, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: cabinet, name: exam_room_nw_cabinet, x: -11.113, y: 11.655, yaw_deg: 0, size: [0.9, 0.45], height: 1.8, blocks: true}
  - {label: cabinet, name: exam_room_w_cabinet, x: -11.188, y: 4.289, yaw_deg: 180, size: [0.9, 0.45], height: 1.8, blocks: true}
  - {label: cabinet, name: exam_room_e_cabinet, x: 11.136, y: 4.338, yaw_deg: 180, size: [0.9, 0.45], height: 1.8, blocks: true}
  - {label: cabinet, name: exam_room_ne_cabinet, x: 11.132, y: 11.684, yaw_deg: -1, size: [0.9, 0.45], height: 1.8, blocks: true}
  - {label: monitor, name: exam_room_nw_bp_monitor_1, x: -10.179, y: 11.173, yaw_deg: 0, size: [0.45, 0.45], height: 1.3, blocks: true}
  - {label: monitor, name: exam_room_nw_bp_monitor_2, x: -11.724, y: 11.429, yaw_deg: 0, size: [0.45, 0.45], height: 1.3, blocks: true}
  - {label: monitor, name: exam_room_w_bp_monitor, x: -11.47, y: 5.06, yaw_deg: 0, size: [0.45, 0.45], height: 1.3, blocks: true}
  - {label: monitor, name: exam_room_e_bp_monitor, x: 12.007, y: 4.648, yaw_deg: 0, size: [0.45, 0.45], height: 1.3, blocks: true}
  # Patient Rooms (West)
  - {label: bed, name: patient_rooms_west_bed_1, x: -10.997, y: 0.231, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: patient_rooms_west_bed_2, x: -11.247, y: -3.581, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: patient_rooms_west_bed_3, x: -11.088, y: -7.01, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: table, name: patient_rooms_west_overbed_table, x: -10.476, y: 1.394, yaw_deg: 0, size: [0.9, 0.4], height: 0.9, blocks: true}
  - {label: bedside table, name: patient_rooms_west_bedside_table, x: -12.15, y: -2.631, yaw_deg: -1, size: [0.45, 0.45], height: 0.75, blocks: true}
  - {label: medical cart, name: patient_rooms_west_cart_1, x: -12.091, y: -1.873, yaw_deg: 90, size: [0.6, 0.45], height: 1, blocks: true}
  - {label: medical cart, name: patient_rooms_west_cart_2, x: -11.523, y: 1.342, yaw_deg: 0, size: [0.6, 0.45], height: 1, blocks: true}
  - {label: trash can, name: patient_rooms_west_waste_cart, x: -10.931, y: -1.948, yaw_deg: 0, size: [0.6, 0.5], height: 1, blocks: true}
  - {label: shelf, name: patient_rooms_west_shelf, x: -9.916, y: 3.564, yaw_deg: 0, size: [1, 0.45], height: 1.8, blocks: true}
  - {label: toilet, name: patient_rooms_west_toilet, x: -7.012, y: 1.418, yaw_deg: 180, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: curtain, name: patient_rooms_west_curtain_1, x: -11.043, y: 0.066, yaw_deg: 90, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: patient_rooms_west_curtain_2, x: -11.031, y: -3.752, yaw_deg: 90, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: patient_rooms_west_curtain_3, x: -11.022, y: -7.278, yaw_deg: 90, size: [2.8, 2.6], height: 2, blocks: false}
  # Patient Rooms (East)
  - {label: bed, name: patient_rooms_east_bed, x: 11.377, y: -7.389, yaw_deg: 179, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: trolley, name: patient_rooms_east_surgical_trolley, x: 11.43, y: 3.563, yaw_deg: 0, size: [0.8, 0.5], height: 0.95, blocks: true}
  - {label: shelf, name: patient_rooms_east_shelf, x: 9.15, y: 3.443, yaw_deg: 0, size: [1, 0.45], height: 1.8, blocks: true}
  - {label: toilet, name: patient_rooms_east_toilet, x: 7.484, y: 1.43, yaw_deg: 180, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: curtain, name: patient_rooms_east_curtain_1, x: 10.959, y: 0.16, yaw_deg: -91, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: patient_rooms_east_curtain_2, x: 11.03, y: -3.701, yaw_deg: -91, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: patient_rooms_east_curtain_3, x: 11.005, y: -6.91, yaw_deg: -91, size: [2.8, 2.6], height: 2, blocks: false}
  # Patient Ward
  - {label: bed, name: patient_ward_bed_1, x: -10.813, y: -13.592, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: patient_ward_bed_2, x: -11.117, y: -17.238, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: patient_ward_bed_3, x: -11.23, y: -21.113, yaw_deg: -179, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: table, name: patient_ward_overbed_table, x: -10.587, y: -12.508, yaw_deg: 179, size: [0.9, 0.4], height: 0.9, blocks: true}
  - {label: iv stand, name: patient_ward_iv_stand, x: -11.097, y: -16.496, yaw_deg: 0, size: [0.45, 0.45], height: 1.9, blocks: true}
  - {label: monitor, name: patient_ward_bp_monitor, x: -9.963, y: -11.936, yaw_deg: 0, size: [0.45, 0.45], height: 1.3, blocks: true}
  - {label: medical cart, name: patient_ward_cart, x: -11.807, y: -16.183, yaw_deg: 90, size: [0.6, 0.45], height: 1, blocks: true}
  - {label: shelf, name: patient_ward_shelf, x: -10.118, y: -10.469, yaw_deg: 0, size: [1, 0.45], height: 1.8, blocks: true}
  - {label: toilet, name: patient_ward_toilet, x: -7.029, y: -12.773, yaw_deg: 180, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: curtain, name: patient_ward_curtain_1, x: -11.022, y: -13.807, yaw_deg: 89, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: patient_ward_curtain_2, x: -11.033, y: -17.61, yaw_deg: 89, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: patient_ward_curtain_3, x: -11.009, y: -21.757, yaw_deg: 89, size: [2.8, 2.6], height: 2, blocks: false}
  # ICU
  - {label: bed, name: icu_bed_1, x: 11.118, y: -14.649, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: icu_bed_2, x: 11.178, y: -18.413, yaw_deg: 180, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: bed, name: icu_bed_3, x: 11.361, y: -21.887, yaw_deg: -179, size: [2.1, 1], height: 0.9, blocks: true}
  - {label: monitor, name: icu_patient_monitor_1, x: 12, y: -13.849, yaw_deg: 180, size: [0.45, 0.45], height: 1.5, blocks: true}  # added
  - {label: iv stand, name: icu_iv_stand_1, x: 12, y: -15.449, yaw_deg: 0, size: [0.45, 0.45], height: 1.9, blocks: true}  # added
  - {label: monitor, name: icu_patient_monitor_2, x: 12, y: -17.613, yaw_deg: 180, size: [0.45, 0.45], height: 1.5, blocks: true}  # added
  - {label: iv stand, name: icu_iv_stand_2, x: 12, y: -19.213, yaw_deg: 0, size: [0.45, 0.45], height: 1.9, blocks: true}  # added
  - {label: monitor, name: icu_patient_monitor_3, x: 12, y: -21.087, yaw_deg: 180, size: [0.45, 0.45], height: 1.5, blocks: true}  # added
  - {label: iv stand, name: icu_iv_stand_3, x: 12, y: -22.687, yaw_deg: 0, size: [0.45, 0.45], height: 1.9, blocks: true}  # added
  - {label: shelf, name: icu_shelf, x: 10.294, y: -10.577, yaw_deg: 180, size: [1, 0.45], height: 1.8, blocks: true}
  - {label: toilet, name: icu_toilet, x: 7.487, y: -12.617, yaw_deg: 180, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: curtain, name: icu_curtain_1, x: 11.137, y: -14.155, yaw_deg: -89, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: icu_curtain_2, x: 11.107, y: -17.847, yaw_deg: -89, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: icu_curtain_3, x: 11.142, y: -21.404, yaw_deg: -89, size: [2.8, 2.6], height: 2, blocks: false}
  # Operating Room (operating theatre and X-ray room)
  - {label: anesthesia machine, name: operating_room_anesthesia_machine, x: -1.285, y: -21.113, yaw_deg: -179, size: [0.8, 0.6], height: 1.5, blocks: true}
  - {label: stretcher, name: operating_room_stretcher, x: -1.832, y: -19.261, yaw_deg: 0, size: [1.9, 0.75], height: 0.9, blocks: true}
  - {label: iv stand, name: operating_room_iv_stand, x: -2.306, y: -20.245, yaw_deg: 0, size: [0.45, 0.45], height: 1.9, blocks: true}
  - {label: medical cart, name: operating_room_instrument_cart_1, x: -1.835, y: -17.588, yaw_deg: 0, size: [0.6, 0.45], height: 1, blocks: true}
  - {label: medical cart, name: operating_room_instrument_cart_2, x: -0.87, y: -17.744, yaw_deg: 0, size: [0.6, 0.45], height: 1, blocks: true}
  - {label: trolley, name: operating_room_surgical_trolley, x: -0.411, y: -22.209, yaw_deg: -91, size: [0.8, 0.5], height: 0.95, blocks: true}
  - {label: shelf, name: operating_room_shelf, x: -2.699, y: -22.418, yaw_deg: 0, size: [1, 0.45], height: 1.8, blocks: true}
  - {label: shower, name: operating_room_shower, x: -1.074, y: -16.403, yaw_deg: 0, size: [0.8, 0.6], height: 2.1, blocks: true}
  - {label: x-ray machine, name: xray_room_xray_machine, x: 1.794, y: -21.333, yaw_deg: 0, size: [1.8, 0.8], height: 1.9, blocks: true}
  - {label: trolley, name: xray_room_surgical_trolley_1, x: 3.118, y: -19.657, yaw_deg: 90, size: [0.8, 0.5], height: 0.95, blocks: true}
  - {label: trolley, name: xray_room_surgical_trolley_2, x: 0.771, y: -19.775, yaw_deg: -90, size: [0.8, 0.5], height: 0.95, blocks: true}
  - {label: trolley, name: xray_room_trolley, x: 0.716, y: -17.15, yaw_deg: 0, size: [0.9, 0.55], height: 1, blocks: true}
  - {label: shelf, name: xray_room_shelf, x: 0.546, y: -18.398, yaw_deg: 90, size: [1, 0.45], height: 1.8, blocks: true}
  - {label: shower, name: xray_room_shower, x: 0.853, y: -16.399, yaw_deg: 0, size: [0.8, 0.6], height: 2.1, blocks: true}
  # Doctors' Offices
  - {label: desk, name: office_west_desk, x: -1.267, y: -5.692, yaw_deg: 0, size: [1.4, 0.7], height: 0.75, blocks: true}
  - {label: desk, name: office_east_desk, x: 1.217, y: -5.609, yaw_deg: 0, size: [1.4, 0.7], height: 0.75, blocks: true}
  - {label: chair, name: office_west_office_chair, x: -1.253, y: -6.45, yaw_deg: 179, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: chair, name: office_east_office_chair, x: 1.202, y: -6.394, yaw_deg: 179, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: chair, name: office_west_chair_1, x: -1.376, y: -0.796, yaw_deg: -89, size: [0.5, 0.5], height: 0.9, blocks: true}
  - {label: chair, name: office_west_chair_2, x: -0.603, y: -0.779, yaw_deg: -89, size: [0.5, 0.5], height: 0.9, blocks: true}
  - {label: chair, name: office_east_chair_1, x: 0.626, y: -0.744, yaw_deg: -88, size: [0.5, 0.5], height: 0.9, blocks: true}
  - {label: chair, name: office_east_chair_2, x: 1.31, y: -0.727, yaw_deg: -88, size: [0.5, 0.5], height: 0.9, blocks: true}
  - {label: cabinet, name: office_west_drawers_1, x: -3.02, y: -6.543, yaw_deg: 90, size: [0.5, 0.45], height: 0.7, blocks: true}
  - {label: cabinet, name: office_west_drawers_2, x: -2.998, y: -5.948, yaw_deg: 90, size: [0.5, 0.45], height: 0.7, blocks: true}
  - {label: cabinet, name: office_east_drawers_1, x: 3.185, y: -6.542, yaw_deg: -89, size: [0.5, 0.45], height: 0.7, blocks: true}
  - {label: cabinet, name: office_east_drawers_2, x: 3.191, y: -5.948, yaw_deg: -89, size: [0.5, 0.45], height: 0.7, blocks: true}
  - {label: trash can, name: office_west_trash_can, x: -0.437, y: -6.578, yaw_deg: 0, size: [0.35, 0.35], height: 0.5, blocks: true}
  - {label: trash can, name: office_east_trash_can, x: 0.316, y: -6.582, yaw_deg: 0, size: [0.35, 0.35], height: 0.5, blocks: true}
  # Staff Lounge
  - {label: sofa, name: staff_lounge_sofa, x: -11.077, y: -30.554, yaw_deg: 90, size: [2, 0.85], height: 0.85, blocks: true}
  - {label: armchair, name: staff_lounge_armchair_1, x: -10.824, y: -28.666, yaw_deg: -89, size: [1, 0.9], height: 0.85, blocks: true}
  - {label: armchair, name: staff_lounge_armchair_2, x: -9.737, y: -28.654, yaw_deg: -89, size: [1, 0.9], height: 0.85, blocks: true}
  - {label: table, name: staff_lounge_coffee_table, x: -10.238, y: -29.914, yaw_deg: 0, size: [0.8, 0.5], height: 0.45, blocks: true}
  - {label: rug, name: staff_lounge_rug, x: -10.734, y: -29.924, yaw_deg: 0, size: [2.5, 1.7], height: 0.02, blocks: false}
  - {label: tv, name: staff_lounge_tv, x: -12.412, y: -28.459, yaw_deg: 180, size: [1.2, 0.1], height: 0.7, blocks: false}
  - {label: kitchen counter, name: staff_lounge_kitchen_counter, x: -11.138, y: -25.694, yaw_deg: 0, size: [1.8, 0.6], height: 0.9, blocks: true}
  - {label: refrigerator, name: staff_lounge_refrigerator, x: -9.282, y: -24.502, yaw_deg: 0, size: [0.7, 0.7], height: 1.8, blocks: true}
  - {label: trash can, name: staff_lounge_trash_can, x: -12.177, y: -27.629, yaw_deg: 0, size: [0.35, 0.35], height: 0.5, blocks: true}
  # Recovery Ward
  - {label: curtain, name: recovery_ward_curtain_1, x: 1.315, y: -30.577, yaw_deg: 180, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: recovery_ward_curtain_2, x: 5.497, y: -30.536, yaw_deg: 180, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: recovery_ward_curtain_3, x: 9.8, y: -30.592, yaw_deg: 180, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: curtain, name: recovery_ward_curtain_4, x: 10.982, y: -26.215, yaw_deg: -91, size: [2.8, 2.6], height: 2, blocks: false}
  - {label: trolley, name: recovery_ward_trolley, x: 7.71, y: -25.133, yaw_deg: -91, size: [1.4, 0.6], height: 1, blocks: true}
  # Restrooms (not a search region)
  - {label: toilet, name: restroom_west_toilet, x: -0.545, y: -11.803, yaw_deg: 180, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: toilet, name: restroom_east_toilet, x: 0.465, y: -11.802, yaw_deg: 0, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: sink, name: restroom_west_sink, x: -3.093, y: -11.899, yaw_deg: 0, size: [0.6, 0.5], height: 0.9, blocks: true}
  - {label: sink, name: restroom_east_sink, x: 3.062, y: -11.881, yaw_deg: 180, size: [0.6, 0.5], height: 0.9, blocks: true}
  # Corridors and storage rooms (not search regions)
  - {label: cleaning cart, name: corridor_cleaning_cart, x: 1.077, y: -8.59, yaw_deg: 0, size: [1, 0.5], height: 1, blocks: true}
  - {label: boxes, name: storage_west_boxes, x: -10.555, y: 15.03, yaw_deg: 0, size: [2, 1.2], height: 1.2, blocks: true}
  - {label: boxes, name: storage_east_boxes, x: 10.823, y: 15.215, yaw_deg: 0, size: [2, 1.2], height: 1.2, blocks: true}
  # Paintings on the walls
  - {label: painting, name: elevator_lobby_painting_1, x: 3.857, y: 14.878, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: elevator_lobby_painting_2, x: -3.742, y: 14.873, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_1, x: -9.915, y: 11.917, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_2, x: 9.989, y: 11.914, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_3, x: -12.428, y: 9.988, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_4, x: -9.089, y: 9.195, yaw_deg: -90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_5, x: 9.065, y: 9.059, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_6, x: 12.397, y: 8.875, yaw_deg: -90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_7, x: -10.213, y: 7.897, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_8, x: 10.596, y: 7.883, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: main_lobby_painting_1, x: -8.945, y: 7.736, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_9, x: -9.083, y: 7.041, yaw_deg: -90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_10, x: 12.397, y: 6.989, yaw_deg: -90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_11, x: 9.065, y: 6.787, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: exam_rooms_painting_12, x: -12.384, y: 6.012, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: patient_rooms_west_painting_1, x: -7.921, y: 0.843, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: patient_rooms_east_painting_1, x: 7.888, y: 0.445, yaw_deg: -90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: doctors_offices_painting_1, x: -2.433, y: -3.386, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: doctors_offices_painting_2, x: 2.408, y: -3.62, yaw_deg: -90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: doctors_offices_painting_3, x: -3.438, y: -6.005, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: doctors_offices_painting_4, x: -1.972, y: -6.922, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: doctors_offices_painting_5, x: 1.147, y: -6.923, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: doctors_offices_painting_6, x: -0.706, y: -6.931, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: restroom_painting_1, x: 1.17, y: -10.133, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: restroom_painting_2, x: -1.147, y: -10.143, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: restroom_painting_3, x: 1.27, y: -12.908, yaw_deg: 180, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: restroom_painting_4, x: -1.061, y: -12.915, yaw_deg: 180, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: patient_ward_painting_1, x: -7.909, y: -13.342, yaw_deg: 90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: icu_painting_1, x: 7.893, y: -13.616, yaw_deg: -90, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: staff_lounge_painting_1, x: -11.74, y: -31.901, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
  - {label: painting, name: staff_lounge_painting_2, x: -9.061, y: -31.924, yaw_deg: 0, size: [0.7, 0.05], height: 0.8, blocks: false}
