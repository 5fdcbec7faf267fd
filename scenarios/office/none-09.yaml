format: mllm-search.scenario/1
id: office-none-09
title: A new intern has been collected by his manager after orientation
environment: office
schedule_type: none
start_time: "10:50"
time_limit_min: 45
robot_start: {region: cafeteria}
query: >-
  Find Oliver Grant, a new intern on his first day, a young man in a light blue shirt with a
  visitor badge, and give him his company laptop.
target:
  name: Oliver Grant
  appearance: {role: intern, clothing: light blue shirt, accessories: [visitor badge]}
  itinerary:
    - {region: meeting_rooms_central, from: "09:00", to: "10:30", activity: orientation, near: table}
    - {region: cubicles_east, from: "10:36", to: "12:00", activity: setting up at his new desk, near: desk}
database:
  - "HR onboarding today: new starters' orientation 09:00-10:30 in the Central Meeting Rooms; managers collect their new starters afterwards."
  - "New starters today: Oliver Grant (intern, manager Raj Patel), Marie Dubois (analyst, manager David Chen)."
  - "Desk allocation: Raj Patel's team sits in the East Cubicles; Oliver Grant gets desk E-12 next to Raj Patel."
  - "IT: laptops for new starters are delivered to their desks by the IT technician."
  - "Conference Room booked 10:00-12:00 by Sofia Lindqvist: campaign workshop."
distractors:
  - name: Marie Dubois
    appearance: {role: analyst, clothing: light blue shirt, accessories: [visitor badge]}
    itinerary:
      - {region: meeting_rooms_central, from: "09:00", to: "10:40", activity: waiting for her manager, near: chair}
      - {region: private_offices, from: "10:45", to: "12:00", activity: meeting her manager, near: chair}
  - name: Raj Patel
    appearance: {role: engineer, clothing: grey hoodie, accessories: [headphones]}
    itinerary:
      - {region: cubicles_east, from: "10:36", to: "12:00", activity: helping Oliver set up, near: desk}
  - name: Jonas Eriksen
    appearance: {role: intern, clothing: light blue shirt}
    itinerary:
      - {region: open_cubicles, from: "10:00", to: "12:00", activity: data entry, near: computer}
rationale: >-
  Orientation ended at 10:30 and managers collect their new starters; Oliver's manager Raj Patel
  sits in the East Cubicles where Oliver has desk E-12, so at 10:50 the East Cubicles are the most
  likely place; the Central Meeting Rooms (orientation) are the fallback. Jonas Eriksen is an
  intern in the same light blue shirt without a badge; Marie Dubois has the badge and shirt but is
  an analyst and waits in the Central Meeting Rooms until 10:40.
