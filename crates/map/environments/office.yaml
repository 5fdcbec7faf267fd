# Built-in OFFICE environment of mllm-search, in the vector floor-plan format of
# docs/environments.md.
#
# It follows the layout of the OSRF ServiceSim office world (repository osrf/servicesim,
# servicesim_competition/worlds/service.world, Apache License 2.0): a one-floor office of about
# 48.9 m x 22.6 m. The walls, door openings, regions and objects below were traced by us for
# mllm-search: walls and doors from the world's 2-D map (servicesim_competition/map/map.png,
# 0.05 m per pixel), objects from the model poses in service.world; footprint sizes are our
# estimates. The frame is the world/map frame of ServiceSim (x east, y north, metres), so poses
# here are poses in the simulated world.
#
# Simplifications:
# - wall centre lines are snapped to the room grid of the world (e.g. 4.5, 10.55, 19.45) and are
#   0.18 m thick (the map draws them 0.05-0.15 m); doors are the ~1.05 m openings of the map;
# - the cubicle partitions are thin 0.06 m walls; as in the world, each cubicle cell is entered
#   through a 0.5 m gap, too narrow for the robot, which sees into the cells from the aisles;
# - L-shaped corner desks are two rectangles (`..._desk` and `..._desk_return`); the four cafe
#   counters and the three kitchen counters are one counter each;
# - the world has no doors to the outside (the elevator and the back door are painted on the
#   walls), so neither has this file; rooms that are empty in the world stay empty.
schema_version: 1
name: office
title: "Office floor with cubicles, meeting rooms and two cafes (after the OSRF ServiceSim office)"
resolution: 0.05
wall_thickness: 0.18   # 0.18 m, not 0.15: band edges then never fall on cell centres at 0.05/0.1 m

# building footprint (the outer wall's centre line)
outline:
  - [-27.3, 0]
  - [21.2, 0]
  - [21.2, 16.45]
  - [21, 16.45]
  - [21, 22.55]
  - [-23, 22.55]
  - [-23, 21.05]
  - [-27.55, 21.05]
  - [-27.55, 4.55]
  - [-27.3, 4.55]

walls:
  # outer shell (the south wall carries the front elevator, the north wall the painted back door)
  - points: [[-27.3, 0], [21.2, 0], [21.2, 16.45], [21, 16.45], [21, 22.55], [-23, 22.55], [-23, 21.05], [-27.55, 21.05], [-27.55, 4.55], [-27.3, 4.55], [-27.3, 0]]
  # executive office: east wall (door at y 18.25..19.3)
  - points: [[-23, 14.95], [-23, 21.05]]
  # executive office: south wall, open staff kitchen below
  - points: [[-27.55, 14.95], [-23, 14.95]]
  # north row, west half: front wall of offices and staff restrooms
  - points: [[-23, 19.45], [-3, 19.45]]
  - points: [[-18.4, 19.45], [-18.4, 22.55]]
  - points: [[-13.8, 19.45], [-13.8, 22.55]]
  - points: [[-9.2, 19.45], [-9.2, 22.55]]
  - points: [[-6.1, 19.45], [-6.1, 22.55]]
  - points: [[-3, 19.45], [-3, 22.55]]
  # north row, east half: front wall of the two small meeting rooms
  - points: [[2.7, 19.45], [11.9, 19.45]]
  - points: [[2.7, 19.45], [2.7, 22.55]]
  - points: [[7.3, 19.45], [7.3, 22.55]]
  # conference room: west wall
  - points: [[11.9, 16.45], [11.9, 22.55]]
  # conference room: south wall (door at x 18.2..19.25)
  - points: [[11.9, 16.45], [21, 16.45]]
  # central block of four meeting rooms
  - points: [[-4.7, 4.5], [4.5, 4.5], [4.5, 16.65], [-4.7, 16.65], [-4.7, 4.5]]
  - points: [[-0.1, 4.5], [-0.1, 16.65]]
  - points: [[-4.7, 10.55], [4.5, 10.55]]
  # south row: front wall of the three meeting rooms, continued as the reception's north wall
  - points: [[-27.55, 4.55], [-6.05, 4.55]]
  - points: [[-21.2, 0], [-21.2, 4.55]]
  - points: [[-15.1, 0], [-15.1, 4.55]]
  - points: [[-9, 0], [-9, 4.55]]
  # public restrooms: front wall, continued west as the reception's partition
  - points: [[4.5, 3.1], [13.6, 3.1]]
  - points: [[7.4, 0], [7.4, 3.1]]
  - points: [[10.5, 0], [10.5, 3.1]]
  # cafeteria: west and north walls (door at y 4.75..5.8)
  - points: [[13.6, 0], [13.6, 10.55], [21.2, 10.55]]
  # employee cubicle partitions (low panels), blocks 31-33 (west) and 34-36 (east)
  # cubicle block 31: 4 x 2 cells, x -21..-13.8, y 6.25..8.75
  - {points: [[-21, 7.5], [-13.8, 7.5]], thickness: 0.06}
  - {points: [[-21, 6.25], [-21, 8.75]], thickness: 0.06}
  - {points: [[-19.2, 6.25], [-19.2, 8.75]], thickness: 0.06}
  - {points: [[-17.4, 6.25], [-17.4, 8.75]], thickness: 0.06}
  - {points: [[-15.6, 6.25], [-15.6, 8.75]], thickness: 0.06}
  - {points: [[-13.8, 6.25], [-13.8, 8.75]], thickness: 0.06}
  - {points: [[-20.5, 8.75], [-19.2, 8.75]], thickness: 0.06}
  - {points: [[-21, 6.25], [-19.7, 6.25]], thickness: 0.06}
  - {points: [[-18.7, 8.75], [-17.4, 8.75]], thickness: 0.06}
  - {points: [[-19.2, 6.25], [-17.9, 6.25]], thickness: 0.06}
  - {points: [[-16.9, 8.75], [-15.6, 8.75]], thickness: 0.06}
  - {points: [[-17.4, 6.25], [-16.1, 6.25]], thickness: 0.06}
  - {points: [[-15.1, 8.75], [-13.8, 8.75]], thickness: 0.06}
  - {points: [[-15.6, 6.25], [-14.3, 6.25]], thickness: 0.06}
  # cubicle block 32: 4 x 2 cells, x -21..-13.8, y 10.75..13.25
  - {points: [[-21, 12], [-13.8, 12]], thickness: 0.06}
  - {points: [[-21, 10.75], [-21, 13.25]], thickness: 0.06}
  - {points: [[-19.2, 10.75], [-19.2, 13.25]], thickness: 0.06}
  - {points: [[-17.4, 10.75], [-17.4, 13.25]], thickness: 0.06}
  - {points: [[-15.6, 10.75], [-15.6, 13.25]], thickness: 0.06}
  - {points: [[-13.8, 10.75], [-13.8, 13.25]], thickness: 0.06}
  - {points: [[-20.5, 13.25], [-19.2, 13.25]], thickness: 0.06}
  - {points: [[-21, 10.75], [-19.7, 10.75]], thickness: 0.06}
  - {points: [[-18.7, 13.25], [-17.4, 13.25]], thickness: 0.06}
  - {points: [[-19.2, 10.75], [-17.9, 10.75]], thickness: 0.06}
  - {points: [[-16.9, 13.25], [-15.6, 13.25]], thickness: 0.06}
  - {points: [[-17.4, 10.75], [-16.1, 10.75]], thickness: 0.06}
  - {points: [[-15.1, 13.25], [-13.8, 13.25]], thickness: 0.06}
  - {points: [[-15.6, 10.75], [-14.3, 10.75]], thickness: 0.06}
  # cubicle block 33: 4 x 2 cells, x -21..-13.8, y 15.25..17.75
  - {points: [[-21, 16.5], [-13.8, 16.5]], thickness: 0.06}
  - {points: [[-21, 15.25], [-21, 17.75]], thickness: 0.06}
  - {points: [[-19.2, 15.25], [-19.2, 17.75]], thickness: 0.06}
  - {points: [[-17.4, 15.25], [-17.4, 17.75]], thickness: 0.06}
  - {points: [[-15.6, 15.25], [-15.6, 17.75]], thickness: 0.06}
  - {points: [[-13.8, 15.25], [-13.8, 17.75]], thickness: 0.06}
  - {points: [[-20.5, 17.75], [-19.2, 17.75]], thickness: 0.06}
  - {points: [[-21, 15.25], [-19.7, 15.25]], thickness: 0.06}
  - {points: [[-18.7, 17.75], [-17.4, 17.75]], thickness: 0.06}
  - {points: [[-19.2, 15.25], [-17.9, 15.25]], thickness: 0.06}
  - {points: [[-16.9, 17.75], [-15.6, 17.75]], thickness: 0.06}
  - {points: [[-17.4, 15.25], [-16.1, 15.25]], thickness: 0.06}
  - {points: [[-15.1, 17.75], [-13.8, 17.75]], thickness: 0.06}
  - {points: [[-15.6, 15.25], [-14.3, 15.25]], thickness: 0.06}
  # cubicle block 34: 3 x 2 cells, x -12..-6.6, y 6.25..8.75
  - {points: [[-12, 7.5], [-6.6, 7.5]], thickness: 0.06}
  - {points: [[-12, 6.25], [-12, 8.75]], thickness: 0.06}
  - {points: [[-10.2, 6.25], [-10.2, 8.75]], thickness: 0.06}
  - {points: [[-8.4, 6.25], [-8.4, 8.75]], thickness: 0.06}
  - {points: [[-6.6, 6.25], [-6.6, 8.75]], thickness: 0.06}
  - {points: [[-11.5, 8.75], [-10.2, 8.75]], thickness: 0.06}
  - {points: [[-12, 6.25], [-10.7, 6.25]], thickness: 0.06}
  - {points: [[-9.7, 8.75], [-8.4, 8.75]], thickness: 0.06}
  - {points: [[-10.2, 6.25], [-8.9, 6.25]], thickness: 0.06}
  - {points: [[-7.9, 8.75], [-6.6, 8.75]], thickness: 0.06}
  - {points: [[-8.4, 6.25], [-7.1, 6.25]], thickness: 0.06}
  # cubicle block 35: 3 x 2 cells, x -12..-6.6, y 10.75..13.25
  - {points: [[-12, 12], [-6.6, 12]], thickness: 0.06}
  - {points: [[-12, 10.75], [-12, 13.25]], thickness: 0.06}
  - {points: [[-10.2, 10.75], [-10.2, 13.25]], thickness: 0.06}
  - {points: [[-8.4, 10.75], [-8.4, 13.25]], thickness: 0.06}
  - {points: [[-6.6, 10.75], [-6.6, 13.25]], thickness: 0.06}
  - {points: [[-11.5, 13.25], [-10.2, 13.25]], thickness: 0.06}
  - {points: [[-12, 10.75], [-10.7, 10.75]], thickness: 0.06}
  - {points: [[-9.7, 13.25], [-8.4, 13.25]], thickness: 0.06}
  - {points: [[-10.2, 10.75], [-8.9, 10.75]], thickness: 0.06}
  - {points: [[-7.9, 13.25], [-6.6, 13.25]], thickness: 0.06}
  - {points: [[-8.4, 10.75], [-7.1, 10.75]], thickness: 0.06}
  # cubicle block 36: 3 x 2 cells, x -12..-6.6, y 15.25..17.75
  - {points: [[-12, 16.5], [-6.6, 16.5]], thickness: 0.06}
  - {points: [[-12, 15.25], [-12, 17.75]], thickness: 0.06}
  - {points: [[-10.2, 15.25], [-10.2, 17.75]], thickness: 0.06}
  - {points: [[-8.4, 15.25], [-8.4, 17.75]], thickness: 0.06}
  - {points: [[-6.6, 15.25], [-6.6, 17.75]], thickness: 0.06}
  - {points: [[-11.5, 17.75], [-10.2, 17.75]], thickness: 0.06}
  - {points: [[-12, 15.25], [-10.7, 15.25]], thickness: 0.06}
  - {points: [[-9.7, 17.75], [-8.4, 17.75]], thickness: 0.06}
  - {points: [[-10.2, 15.25], [-8.9, 15.25]], thickness: 0.06}
  - {points: [[-7.9, 17.75], [-6.6, 17.75]], thickness: 0.06}
  - {points: [[-8.4, 15.25], [-7.1, 15.25]], thickness: 0.06}

# door openings (all open), jambs on the wall centre lines
doors:
  - {name: executive_office, from: [-23, 18.25], to: [-23, 19.3]}
  - {name: private_office_c, from: [-21.2, 19.45], to: [-20.15, 19.45]}
  - {name: private_office_b, from: [-16.6, 19.45], to: [-15.55, 19.45]}
  - {name: private_office_a, from: [-12, 19.45], to: [-10.95, 19.45]}
  - {name: staff_restroom_b, from: [-7.4, 19.45], to: [-6.35, 19.45]}
  - {name: staff_restroom_a, from: [-4.3, 19.45], to: [-3.15, 19.45]}
  - {name: meeting_room_e, from: [4.5, 19.45], to: [5.55, 19.45]}
  - {name: meeting_room_d, from: [9.1, 19.45], to: [10.15, 19.45]}
  - {name: conference_room, from: [18.2, 16.45], to: [19.25, 16.45]}
  - {name: private_meeting_room_a, from: [-4.7, 6.25], to: [-4.7, 7.3]}
  - {name: private_meeting_room_b, from: [-4.7, 12.35], to: [-4.7, 13.4]}
  - {name: public_meeting_room_b, from: [4.5, 7.75], to: [4.5, 8.8]}
  - {name: public_meeting_room_c, from: [4.5, 13.85], to: [4.5, 14.9]}
  - {name: private_meeting_room_e, from: [-25.5, 4.55], to: [-24.45, 4.55]}
  - {name: private_meeting_room_d, from: [-19.4, 4.55], to: [-18.35, 4.55]}
  - {name: private_meeting_room_c, from: [-13.3, 4.55], to: [-12.25, 4.55]}
  - {name: public_restroom_a, from: [7.55, 3.1], to: [8.75, 3.1]}
  - {name: public_restroom_b, from: [10.8, 3.1], to: [11.85, 3.1]}
  - {name: cafeteria, from: [13.6, 4.75], to: [13.6, 5.8]}

regions:
  - id: reception_area
    name: "Reception Area"
    description: "Front entrance lobby with the reception desk, the elevator, two sofas facing a TV, a lounge chair and a coffee table with a coffee machine"
    polygon: [[-9, 0], [7.4, 0], [7.4, 3.1], [4.5, 3.1], [4.5, 4.5], [-4.7, 4.5], [-4.7, 4.55], [-9, 4.55]]
  - id: back_lobby
    name: "Back Lobby"
    description: "Back entrance hall with a second reception desk, two lounge chairs, a mini fridge and a trash can"
    polygon: [[-4.7, 16.65], [11.9, 16.65], [11.9, 19.45], [2.7, 19.45], [2.7, 22.55], [-3, 22.55], [-3, 19.45], [-4.7, 19.45]]
  - id: conference_room
    name: "Conference Room"
    description: "Large conference room with a long conference table, ten chairs and a whiteboard"
    polygon: [[11.9, 16.45], [21, 16.45], [21, 22.55], [11.9, 22.55]]
  - id: meeting_rooms_north
    name: "North Meeting Rooms"
    description: "Two small meeting rooms off the back lobby, each with a corner desk, a computer and an office chair; one has a storage box, the other a trash can"
    polygons:
      - [[2.7, 19.45], [7.3, 19.45], [7.3, 22.55], [2.7, 22.55]]
      - [[7.3, 19.45], [11.9, 19.45], [11.9, 22.55], [7.3, 22.55]]
  - id: meeting_rooms_central
    name: "Central Meeting Rooms"
    description: "Block of four meeting rooms in the middle of the floor; two have a conference table with six chairs and a whiteboard, two are empty"
    polygons:
      - [[-4.7, 4.5], [-0.1, 4.5], [-0.1, 10.55], [-4.7, 10.55]]
      - [[-4.7, 10.55], [-0.1, 10.55], [-0.1, 16.65], [-4.7, 16.65]]
      - [[-0.1, 4.5], [4.5, 4.5], [4.5, 10.55], [-0.1, 10.55]]
      - [[-0.1, 10.55], [4.5, 10.55], [4.5, 16.65], [-0.1, 16.65]]
  - id: cafeteria
    name: "Cafeteria"
    description: "Public cafe with six small tables and 24 chairs, a kitchen counter with microwaves and coffee machines, two refrigerators, a dishwasher and a TV"
    polygon: [[13.6, 0], [21.2, 0], [21.2, 10.55], [13.6, 10.55]]
  - id: open_cubicles
    name: "Open Cubicles"
    description: "Open-plan workspace with two four-desk cubicle islands and a row of four corner desks, each with a computer and an office chair"
    polygon: [[4.5, 3.1], [13.6, 3.1], [13.6, 10.55], [21.2, 10.55], [21.2, 16.45], [11.9, 16.45], [11.9, 16.65], [4.5, 16.65]]
  - id: cubicles_east
    name: "East Cubicles"
    description: "Employee cubicle area with 18 desks in three rows of partitioned cubicles, between the central meeting rooms and the west cubicles"
    polygon: [[-13, 4.55], [-4.7, 4.55], [-4.7, 19.45], [-13, 19.45]]
  - id: cubicles_west
    name: "West Cubicles"
    description: "Employee cubicle area with 24 desks in three rows of partitioned cubicles, next to the staff kitchen"
    polygon: [[-22.5, 4.55], [-13, 4.55], [-13, 19.45], [-23, 19.45], [-23, 14.95], [-22.5, 14.95]]
  - id: staff_kitchen
    name: "Staff Kitchen"
    description: "Employee kitchen with a counter, microwaves, coffee machines, two refrigerators, a dishwasher, two tables with eight chairs and a sofa"
    polygon: [[-27.55, 4.55], [-22.5, 4.55], [-22.5, 14.95], [-27.55, 14.95]]
  - id: executive_office
    name: "Executive Office"
    description: "Large corner office with two corner desks, two computers, two office chairs and a mini fridge"
    polygon: [[-27.55, 14.95], [-23, 14.95], [-23, 21.05], [-27.55, 21.05]]
  - id: private_offices
    name: "Private Offices"
    description: "Three private offices along the north wall; the west one has a corner desk with a computer, an office chair and a mini fridge, the other two are empty"
    polygons:
      - [[-23, 19.45], [-18.4, 19.45], [-18.4, 22.55], [-23, 22.55]]
      - [[-18.4, 19.45], [-13.8, 19.45], [-13.8, 22.55], [-18.4, 22.55]]
      - [[-13.8, 19.45], [-9.2, 19.45], [-9.2, 22.55], [-13.8, 22.55]]
  - id: meeting_rooms_south
    name: "South Meeting Rooms"
    description: "Three empty meeting rooms along the south wall, opening onto the cubicle aisle"
    polygons:
      - [[-27.3, 0], [-21.2, 0], [-21.2, 4.55], [-27.3, 4.55]]
      - [[-21.2, 0], [-15.1, 0], [-15.1, 4.55], [-21.2, 4.55]]
      - [[-15.1, 0], [-9, 0], [-9, 4.55], [-15.1, 4.55]]
  - id: restrooms
    name: "Restrooms"
    description: "Two public restrooms next to the reception and two staff restrooms off the back lobby, with toilets and trash cans"
    polygons:
      - [[7.4, 0], [10.5, 0], [10.5, 3.1], [7.4, 3.1]]
      - [[10.5, 0], [13.6, 0], [13.6, 3.1], [10.5, 3.1]]
      - [[-9.2, 19.45], [-6.1, 19.45], [-6.1, 22.55], [-9.2, 22.55]]
      - [[-6.1, 19.45], [-3, 19.45], [-3, 22.55], [-6.1, 22.55]]

# objects: label = category, x/y = footprint centre, size = [length along the object's x, width]
objects:
  # Reception Area (front entrance)
  - {label: reception desk, name: front_reception_desk, x: -2.9, y: 4.1, yaw_deg: 0, size: [2.4, 0.6], height: 1.1, blocks: true}
  - {label: elevator, name: front_elevator, x: 0, y: 0.1, yaw_deg: 0, size: [3, 0.1], height: 2.5, blocks: false}
  - {label: sofa, name: front_sofa_west, x: -7.9, y: 1.6, yaw_deg: 90, size: [2, 0.9], height: 0.8, blocks: true}
  - {label: sofa, name: front_sofa_east, x: 6.36, y: 1.6, yaw_deg: -90, size: [2, 0.9], height: 0.8, blocks: true}
  - {label: chair, name: front_lounge_chair, x: 4.9, y: 2.6, yaw_deg: -90, size: [0.75, 0.75], height: 0.8, blocks: true}
  - {label: tv, name: front_tv, x: 3, y: 1.11, yaw_deg: 90, size: [1.5, 0.5], height: 1.3, blocks: true}
  - {label: table, name: front_coffee_table, x: -8.3, y: 3.85, yaw_deg: 0, size: [0.8, 0.8], height: 0.75, blocks: true}
  - {label: coffee machine, name: front_coffee_machine, x: -8.25, y: 3.85, yaw_deg: 90, size: [0.25, 0.3], height: 0.35, blocks: false}
  # Restrooms
  - {label: toilet, name: public_restroom_a_toilet, x: 8.4, y: 0.9, yaw_deg: 180, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: trash can, name: public_restroom_a_trash_can, x: 9.9, y: 0.65, yaw_deg: -45, size: [0.3, 0.3], height: 0.4, blocks: true}
  - {label: toilet, name: public_restroom_b_toilet, x: 11.5, y: 0.9, yaw_deg: 180, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: trash can, name: public_restroom_b_trash_can, x: 13, y: 0.65, yaw_deg: -45, size: [0.3, 0.3], height: 0.4, blocks: true}
  - {label: toilet, name: staff_restroom_a_toilet, x: -3.9, y: 21.6, yaw_deg: 0, size: [0.7, 0.45], height: 0.8, blocks: true}
  - {label: trash can, name: staff_restroom_a_trash_can, x: -5.4, y: 21.85, yaw_deg: 135, size: [0.3, 0.3], height: 0.4, blocks: true}
  # Cafeteria (public cafe)
  - {label: kitchen counter, name: cafe_counter, x: 18.6, y: 0.33, yaw_deg: 0, size: [4.8, 0.67], height: 0.92, blocks: true}
  - {label: microwave, name: cafe_microwave_1, x: 20.64, y: 0.46, yaw_deg: 180, size: [0.5, 0.35], height: 0.3, blocks: false}
  - {label: microwave, name: cafe_microwave_2, x: 20.08, y: 0.46, yaw_deg: 180, size: [0.5, 0.35], height: 0.3, blocks: false}
  - {label: coffee machine, name: cafe_coffee_machine_1, x: 19.52, y: 0.46, yaw_deg: 180, size: [0.25, 0.3], height: 0.35, blocks: false}
  - {label: coffee machine, name: cafe_coffee_machine_2, x: 19.24, y: 0.46, yaw_deg: 180, size: [0.25, 0.3], height: 0.35, blocks: false}
  - {label: coffee machine, name: cafe_coffee_machine_3, x: 18.96, y: 0.46, yaw_deg: 180, size: [0.25, 0.3], height: 0.35, blocks: false}
  - {label: dishwasher, name: cafe_dishwasher, x: 15.88, y: 0.35, yaw_deg: 180, size: [0.6, 0.6], height: 0.85, blocks: true}
  - {label: refrigerator, name: cafe_refrigerator_1, x: 15.1, y: 0.44, yaw_deg: 180, size: [0.78, 0.72], height: 1.8, blocks: true}
  - {label: refrigerator, name: cafe_refrigerator_2, x: 14.29, y: 0.44, yaw_deg: 180, size: [0.78, 0.72], height: 1.8, blocks: true}
  - {label: tv, name: cafe_tv, x: 14.7, y: 9.51, yaw_deg: 45, size: [1.5, 0.5], height: 1.3, blocks: true}
  - {label: table, name: cafe_table_1, x: 19.687, y: 2.936, yaw_deg: 135, size: [0.8, 0.8], height: 0.75, blocks: true}
  - {label: chair, name: cafe_chair_1, x: 20.187, y: 2.436, yaw_deg: -49.2, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_2, x: 19.187, y: 2.436, yaw_deg: -141.4, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_3, x: 20.187, y: 3.436, yaw_deg: 59.2, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_4, x: 19.187, y: 3.436, yaw_deg: 122.2, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: table, name: cafe_table_2, x: 17.273, y: 3.136, yaw_deg: 135, size: [0.8, 0.8], height: 0.75, blocks: true}
  - {label: chair, name: cafe_chair_5, x: 17.773, y: 2.636, yaw_deg: -70.4, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_6, x: 16.773, y: 2.636, yaw_deg: -129.4, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_7, x: 17.773, y: 3.636, yaw_deg: 48.5, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_8, x: 16.773, y: 3.636, yaw_deg: 111.6, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: table, name: cafe_table_3, x: 19.61, y: 5.73, yaw_deg: 135, size: [0.8, 0.8], height: 0.75, blocks: true}
  - {label: chair, name: cafe_chair_9, x: 20.11, y: 5.23, yaw_deg: -48.5, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_10, x: 19.11, y: 5.23, yaw_deg: -106.8, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_11, x: 20.11, y: 6.23, yaw_deg: 30, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_12, x: 19.11, y: 6.23, yaw_deg: 152.5, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: table, name: cafe_table_4, x: 17.299, y: 5.54, yaw_deg: 135, size: [0.8, 0.8], height: 0.75, blocks: true}
  - {label: chair, name: cafe_chair_13, x: 17.799, y: 5.04, yaw_deg: -70.4, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_14, x: 16.799, y: 5.04, yaw_deg: -146.6, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_15, x: 17.799, y: 6.04, yaw_deg: 38.5, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_16, x: 16.799, y: 6.04, yaw_deg: 132.5, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: table, name: cafe_table_5, x: 19.763, y: 8.676, yaw_deg: 135, size: [0.8, 0.8], height: 0.75, blocks: true}
  - {label: chair, name: cafe_chair_17, x: 20.263, y: 8.176, yaw_deg: -53, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_18, x: 19.263, y: 8.176, yaw_deg: -126, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_19, x: 20.263, y: 9.176, yaw_deg: 29.2, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_20, x: 19.263, y: 9.176, yaw_deg: 141.3, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: table, name: cafe_table_6, x: 17.524, y: 8.81, yaw_deg: 135, size: [0.8, 0.8], height: 0.75, blocks: true}
  - {label: chair, name: cafe_chair_21, x: 18.024, y: 8.31, yaw_deg: -39.3, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_22, x: 17.024, y: 8.31, yaw_deg: -107.4, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_23, x: 18.024, y: 9.31, yaw_deg: 41.6, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: cafe_chair_24, x: 17.024, y: 9.31, yaw_deg: 107.7, size: [0.5, 0.5], height: 0.85, blocks: true}
  # Conference Room
  - {label: table, name: conference_table, x: 15.6, y: 19.5, yaw_deg: 0, size: [4.4, 1.2], height: 0.76, blocks: true}
  - {label: chair, name: conference_chair_1, x: 17.6, y: 20.089, yaw_deg: -5.2, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_2, x: 17.6, y: 18.299, yaw_deg: 157.9, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_3, x: 16.7, y: 20.051, yaw_deg: 21.9, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_4, x: 16.7, y: 18.565, yaw_deg: 161.4, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_5, x: 15.8, y: 20.552, yaw_deg: -2.7, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_6, x: 15.8, y: 18.357, yaw_deg: -166.8, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_7, x: 14.9, y: 20.704, yaw_deg: -0.1, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_8, x: 14.9, y: 18.279, yaw_deg: -169.3, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_9, x: 14, y: 20.875, yaw_deg: 8.3, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: conference_chair_10, x: 14, y: 18.44, yaw_deg: 174, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: whiteboard, name: conference_whiteboard, x: 19.425, y: 21.075, yaw_deg: -42.9, size: [1.5, 0.6], height: 1.9, blocks: true}
  # Central Meeting Rooms (public meeting room B, east side, and private meeting room A, west side; the other two are empty)
  - {label: table, name: meeting_room_b_table, x: 2.1, y: 6.45, yaw_deg: 90, size: [2.4, 1], height: 0.76, blocks: true}
  - {label: chair, name: meeting_room_b_chair_1, x: 1.456, y: 7.35, yaw_deg: 78.4, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_b_chair_2, x: 2.735, y: 7.35, yaw_deg: -76.9, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_b_chair_3, x: 1.468, y: 6.45, yaw_deg: 104.7, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_b_chair_4, x: 2.81, y: 6.45, yaw_deg: -95.9, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_b_chair_5, x: 1.314, y: 5.55, yaw_deg: 86.6, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_b_chair_6, x: 2.893, y: 5.55, yaw_deg: -90.1, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: whiteboard, name: meeting_room_b_whiteboard, x: 0.82, y: 9.4, yaw_deg: 62.4, size: [1.5, 0.6], height: 1.9, blocks: true}
  - {label: table, name: meeting_room_a_table, x: -2.2, y: 8.55, yaw_deg: 90, size: [2.4, 1], height: 0.76, blocks: true}
  - {label: chair, name: meeting_room_a_chair_1, x: -1.48, y: 7.65, yaw_deg: -87.9, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_a_chair_2, x: -2.801, y: 7.65, yaw_deg: 110.7, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_a_chair_3, x: -1.666, y: 8.55, yaw_deg: -78.9, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_a_chair_4, x: -2.995, y: 8.55, yaw_deg: 106, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_a_chair_5, x: -1.48, y: 9.45, yaw_deg: -69.4, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: chair, name: meeting_room_a_chair_6, x: -2.779, y: 9.45, yaw_deg: 79.5, size: [0.55, 0.55], height: 0.95, blocks: true}
  - {label: whiteboard, name: meeting_room_a_whiteboard, x: -0.92, y: 5.6, yaw_deg: -117.6, size: [1.5, 0.6], height: 1.9, blocks: true}
  # North Meeting Rooms (meeting rooms D and E)
  - {label: desk, name: meeting_room_d_desk, x: 7.775, y: 21.575, yaw_deg: 90, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: meeting_room_d_desk_return, x: 8.325, y: 22.125, yaw_deg: 90, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: meeting_room_d_computer, x: 7.85, y: 21.28, yaw_deg: 90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: meeting_room_d_chair, x: 9.399, y: 21.305, yaw_deg: -128.4, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: box, name: meeting_room_d_box, x: 7.8, y: 20, yaw_deg: 0, size: [0.5, 0.4], height: 0.4, blocks: true}
  - {label: desk, name: meeting_room_e_desk, x: 3.175, y: 21.575, yaw_deg: 90, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: meeting_room_e_desk_return, x: 3.725, y: 22.125, yaw_deg: 90, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: meeting_room_e_computer, x: 3.25, y: 21.28, yaw_deg: 90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: meeting_room_e_chair, x: 4.095, y: 21.266, yaw_deg: -142.2, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: trash can, name: meeting_room_e_trash_can, x: 3.2, y: 20, yaw_deg: 0, size: [0.3, 0.3], height: 0.4, blocks: true}
  # Private Offices (office C; offices A and B are empty)
  - {label: desk, name: private_office_c_desk, x: -22.525, y: 21.575, yaw_deg: 90, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: private_office_c_desk_return, x: -21.975, y: 22.125, yaw_deg: 90, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: private_office_c_computer, x: -22.45, y: 21.28, yaw_deg: 90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: private_office_c_chair, x: -21.443, y: 21.162, yaw_deg: -147.5, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: refrigerator, name: private_office_c_mini_fridge, x: -22.5, y: 20, yaw_deg: 0, size: [0.5, 0.5], height: 0.85, blocks: true}
  # Executive Office
  - {label: desk, name: executive_desk_west, x: -26.575, y: 15.375, yaw_deg: 180, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: executive_desk_west_return, x: -27.125, y: 15.925, yaw_deg: 180, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: executive_computer_west, x: -26.28, y: 15.45, yaw_deg: 180, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: executive_chair_west, x: -26.108, y: 16.468, yaw_deg: -49.3, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: desk, name: executive_desk_east, x: -23.375, y: 15.925, yaw_deg: -90, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: executive_desk_east_return, x: -23.925, y: 15.375, yaw_deg: -90, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: executive_computer_east, x: -23.45, y: 16.22, yaw_deg: -90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: executive_chair_east, x: -24.967, y: 16.173, yaw_deg: 72.1, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: refrigerator, name: executive_mini_fridge, x: -27.1, y: 20.4, yaw_deg: -90, size: [0.5, 0.5], height: 0.85, blocks: true}
  # Open Cubicles: two four-desk islands (a cross of two 3.7 m x 1.5 m desk bars) and four corner desks
  - {label: desk, name: cubicle_island_25_desk_ew, x: 9, y: 7.5, yaw_deg: 0, size: [3.7, 1.5], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_island_25_desk_ns, x: 9, y: 7.5, yaw_deg: 90, size: [3.7, 1.5], height: 0.76, blocks: true}
  - {label: computer, name: cubicle_island_25_computer_1, x: 8.55, y: 6.28, yaw_deg: -90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_island_25_chair_1, x: 7.771, y: 6.207, yaw_deg: 142.6, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: computer, name: cubicle_island_25_computer_2, x: 7.78, y: 7.95, yaw_deg: 180, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_island_25_chair_2, x: 7.733, y: 8.673, yaw_deg: 11.3, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: computer, name: cubicle_island_25_computer_3, x: 10.22, y: 7.05, yaw_deg: 0, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_island_25_chair_3, x: 10.227, y: 6.347, yaw_deg: -145, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: computer, name: cubicle_island_25_computer_4, x: 9.45, y: 8.72, yaw_deg: 90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_island_25_chair_4, x: 10.238, y: 8.755, yaw_deg: -12.7, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: desk, name: cubicle_island_26_desk_ew, x: 9, y: 13.5, yaw_deg: 0, size: [3.7, 1.5], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_island_26_desk_ns, x: 9, y: 13.5, yaw_deg: 90, size: [3.7, 1.5], height: 0.76, blocks: true}
  - {label: computer, name: cubicle_island_26_computer_1, x: 7.78, y: 13.05, yaw_deg: 0, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_island_26_chair_1, x: 7.809, y: 12.24, yaw_deg: 137.6, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: computer, name: cubicle_island_26_computer_2, x: 8.55, y: 14.72, yaw_deg: -90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_island_26_chair_2, x: 7.708, y: 14.768, yaw_deg: 28.5, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: computer, name: cubicle_island_26_computer_3, x: 10.22, y: 13.05, yaw_deg: 0, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_island_26_chair_3, x: 10.166, y: 12.251, yaw_deg: -101, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: computer, name: cubicle_island_26_computer_4, x: 10.22, y: 13.95, yaw_deg: 180, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_island_26_chair_4, x: 10.224, y: 14.714, yaw_deg: -59.5, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: desk, name: cubicle_27_desk, x: 14.525, y: 10.975, yaw_deg: 180, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_27_desk_return, x: 13.975, y: 11.525, yaw_deg: 180, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: cubicle_27_computer, x: 14.05, y: 11.82, yaw_deg: 90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_27_chair, x: 14.864, y: 11.753, yaw_deg: -13.6, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: desk, name: cubicle_28_desk, x: 16.425, y: 10.975, yaw_deg: 180, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_28_desk_return, x: 15.875, y: 11.525, yaw_deg: 180, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: cubicle_28_computer, x: 15.95, y: 11.82, yaw_deg: 90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_28_chair, x: 16.761, y: 12.571, yaw_deg: -68.2, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: desk, name: cubicle_29_desk, x: 18.325, y: 10.975, yaw_deg: 180, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_29_desk_return, x: 17.775, y: 11.525, yaw_deg: 180, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: cubicle_29_computer, x: 17.85, y: 11.82, yaw_deg: 90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_29_chair, x: 18.761, y: 11.998, yaw_deg: -75.9, size: [0.6, 0.6], height: 1, blocks: true}
  - {label: desk, name: cubicle_30_desk, x: 20.225, y: 10.975, yaw_deg: 180, size: [1.85, 0.75], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_30_desk_return, x: 19.675, y: 11.525, yaw_deg: 180, size: [0.75, 1.85], height: 0.76, blocks: true}
  - {label: computer, name: cubicle_30_computer, x: 19.75, y: 11.82, yaw_deg: 90, size: [0.5, 0.25], height: 0.45, blocks: false}
  - {label: chair, name: cubicle_30_chair, x: 20.46, y: 11.877, yaw_deg: -34.8, size: [0.6, 0.6], height: 1, blocks: true}
  # East and West Cubicles: one desk per partitioned cell, against the block's middle partition
  - {label: desk, name: cubicle_31_desk_1, x: -20.116, y: 7.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_31_desk_2, x: -20.116, y: 7.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_31_desk_3, x: -18.316, y: 7.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_31_desk_4, x: -18.316, y: 7.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_31_desk_5, x: -16.516, y: 7.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_31_desk_6, x: -16.516, y: 7.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_31_desk_7, x: -14.716, y: 7.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_31_desk_8, x: -14.716, y: 7.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_32_desk_1, x: -20.116, y: 12.4, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_32_desk_2, x: -20.116, y: 11.6, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_32_desk_3, x: -18.316, y: 12.4, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_32_desk_4, x: -18.316, y: 11.6, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_32_desk_5, x: -16.516, y: 12.4, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_32_desk_6, x: -16.516, y: 11.6, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_32_desk_7, x: -14.716, y: 12.4, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_32_desk_8, x: -14.716, y: 11.6, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_33_desk_1, x: -20.116, y: 16.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_33_desk_2, x: -20.116, y: 16.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_33_desk_3, x: -18.316, y: 16.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_33_desk_4, x: -18.316, y: 16.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_33_desk_5, x: -16.516, y: 16.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_33_desk_6, x: -16.516, y: 16.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_33_desk_7, x: -14.716, y: 16.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_33_desk_8, x: -14.716, y: 16.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_34_desk_1, x: -11.116, y: 7.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_34_desk_2, x: -11.116, y: 7.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_34_desk_3, x: -9.316, y: 7.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_34_desk_4, x: -9.316, y: 7.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_34_desk_5, x: -7.516, y: 7.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_34_desk_6, x: -7.516, y: 7.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_35_desk_1, x: -11.116, y: 12.4, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_35_desk_2, x: -11.116, y: 11.6, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_35_desk_3, x: -9.316, y: 12.4, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_35_desk_4, x: -9.316, y: 11.6, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_35_desk_5, x: -7.516, y: 12.4, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_35_desk_6, x: -7.516, y: 11.6, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_36_desk_1, x: -11.116, y: 16.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_36_desk_2, x: -11.116, y: 16.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_36_desk_3, x: -9.316, y: 16.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_36_desk_4, x: -9.316, y: 16.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_36_desk_5, x: -7.516, y: 16.9, yaw_deg: 0, size: [1.4, 0.6], height: 0.76, blocks: true}
  - {label: desk, name: cubicle_36_desk_6, x: -7.516, y: 16.1, yaw_deg: 180, size: [1.4, 0.6], height: 0.76, blocks: true}
  # Staff Kitchen (open to the west cubicles)
  - {label: kitchen counter, name: kitchen_counter, x: -27.13, y: 13.05, yaw_deg: 90, size: [3.6, 0.67], height: 0.92, blocks: true}
  - {label: microwave, name: kitchen_microwave_1, x: -27.1, y: 14.47, yaw_deg: 90, size: [0.5, 0.35], height: 0.3, blocks: false}
  - {label: microwave, name: kitchen_microwave_2, x: -27.1, y: 13.9, yaw_deg: 90, size: [0.5, 0.35], height: 0.3, blocks: false}
  - {label: coffee machine, name: kitchen_coffee_machine_1, x: -27, y: 13.21, yaw_deg: 90, size: [0.25, 0.3], height: 0.35, blocks: false}
  - {label: coffee machine, name: kitchen_coffee_machine_2, x: -27, y: 12.91, yaw_deg: 90, size: [0.25, 0.3], height: 0.35, blocks: false}
  - {label: dishwasher, name: kitchen_dishwasher, x: -27.12, y: 10.92, yaw_deg: 90, size: [0.6, 0.6], height: 0.85, blocks: true}
  - {label: refrigerator, name: kitchen_refrigerator_1, x: -27.07, y: 10.1, yaw_deg: 90, size: [0.78, 0.72], height: 1.8, blocks: true}
  - {label: refrigerator, name: kitchen_refrigerator_2, x: -27.07, y: 9.27, yaw_deg: 90, size: [0.78, 0.72], height: 1.8, blocks: true}
  - {label: trash can, name: kitchen_trash_can, x: -27, y: 8.18, yaw_deg: 0, size: [0.3, 0.3], height: 0.4, blocks: true}
  - {label: sofa, name: kitchen_sofa, x: -26.52, y: 6.06, yaw_deg: 90, size: [2, 0.9], height: 0.8, blocks: true}
  - {label: table, name: kitchen_table_1, x: -24, y: 12.22, yaw_deg: 90, size: [1.6, 0.9], height: 0.75, blocks: true}
  - {label: table, name: kitchen_table_2, x: -24, y: 8.73, yaw_deg: 90, size: [1.6, 0.9], height: 0.75, blocks: true}
  - {label: chair, name: kitchen_chair_1, x: -23, y: 12.5, yaw_deg: 17, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: kitchen_chair_2, x: -23, y: 11.75, yaw_deg: -23.8, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: kitchen_chair_3, x: -23, y: 9.15, yaw_deg: 13.7, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: kitchen_chair_4, x: -23, y: 8.34, yaw_deg: 18.8, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: kitchen_chair_5, x: -25, y: 12.5, yaw_deg: -161.3, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: kitchen_chair_6, x: -25, y: 11.75, yaw_deg: 178.7, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: kitchen_chair_7, x: -25, y: 9.15, yaw_deg: -178.8, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: chair, name: kitchen_chair_8, x: -25, y: 8.34, yaw_deg: 159, size: [0.5, 0.5], height: 0.85, blocks: true}
  # Back Lobby (back entrance)
  - {label: reception desk, name: back_reception_desk, x: 0, y: 17, yaw_deg: 180, size: [2.4, 0.6], height: 1.1, blocks: true}
  - {label: chair, name: back_lounge_chair_1, x: 1.438, y: 21.682, yaw_deg: -101.8, size: [0.75, 0.75], height: 0.8, blocks: true}
  - {label: chair, name: back_lounge_chair_2, x: 1.877, y: 20.036, yaw_deg: 132.3, size: [0.75, 0.75], height: 0.8, blocks: true}
  - {label: refrigerator, name: back_mini_fridge, x: -0.18, y: 22, yaw_deg: -90, size: [0.5, 0.5], height: 0.85, blocks: true}
  - {label: trash can, name: back_trash_can, x: -0.97, y: 22.03, yaw_deg: -90, size: [0.3, 0.3], height: 0.4, blocks: true}
  - {label: door, name: back_entrance_door, x: -2.25, y: 22.45, yaw_deg: 0, size: [1.5, 0.1], height: 2.2, blocks: false}
